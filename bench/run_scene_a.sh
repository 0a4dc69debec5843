#!/usr/bin/env bash
# run_scene_a.sh — the Scene A kernel benchmark, sedem and LAMMPS side by side, in one command.
#
#   bench/run_scene_a.sh [-n STEPS] [-r REPS] [--sedem-warmup W] [--callgrind] ...
#
# 1. builds bench_scene_a (cmake, Ninja, Release, at most 2 jobs) if needed;
# 2. makes sure the LAMMPS packing exists in the cache dir (bench/.cache), generating it with the
#    peer's in.gen2d if it is absent (2 MPI ranks, ~2 minutes), and converts settled.restart into a
#    full-precision dump for sedem (LAMMPS's own settled.dump has 6 significant digits, which at
#    x ~ 8000 m is 1 cm, far coarser than the contact overlaps: 8.5% of the contacts vanish);
# 3. runs REPS repetitions, interleaved, of: LAMMPS gran/hooke/history on 1 rank, on 2 ranks,
#    sedem on 1 thread, on 2 threads — STEPS timed steps each;
# 4. prints medians per configuration and the LAMMPS/sedem ratios, and writes them, with the raw
#    per-run lines, to bench/results/scene_a-<date>.txt.
# See bench/README.md for what is measured and how to read it.
set -euo pipefail
export LC_ALL=C

usage() {
    cat <<'EOF'
usage: bench/run_scene_a.sh [options]
  -n, --steps N          timed steps per run (default 10000; env SEDEM_BENCH_STEPS)
  -r, --reps R           repetitions of the 4 configurations (default 3; env SEDEM_BENCH_REPS)
  --sedem-warmup W       untimed sedem steps before timing (default 40000; env SEDEM_BENCH_WARMUP).
                         LAMMPS warms up 500 steps from its restart, which keeps the contact
                         history; sedem starts from the dump without it and needs ~35000 steps to
                         re-settle (see README). --sedem-warmup 500 gives the like-for-like count.
  --walls XL,XR          x (m) of sedem's side walls (default -40,8040; env SEDEM_BENCH_WALLS)
  --skip-lammps          run only the sedem configurations (development)
  --callgrind            also run sedem 1 thread under valgrind --tool=callgrind and report
                         instructions per particle-step of the timed steps only
  --callgrind-steps S    counted steps under callgrind (default 500)
  --callgrind-warmup W   warm-up steps under callgrind (default: the --sedem-warmup value; not
                         counted, and run uninstrumented, ~5x slower than native)
  --results-dir DIR      where to write scene_a-<date>.txt (default bench/results; env SEDEM_RESULTS_DIR)
  -h, --help
environment: SEDEM_PEERS_DIR (LAMMPS peer scene dir, default <repo>/../shared/bench/peers/lammps),
  SEDEM_BENCH_CACHE (default bench/.cache), SEDEM_BUILD_DIR (default <repo>/build),
  SEDEM_GEN_NRUN (steps of in.gen2d when generating the packing, default 120000),
  SEDEM_LMP (default lmp), SEDEM_MPIRUN (default "mpirun --allow-run-as-root")
EOF
}

die() { echo "run_scene_a: $*" >&2; exit 1; }
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(git -C "$HERE" rev-parse --show-toplevel 2>/dev/null) || ROOT=$(cd "$HERE/.." && pwd)
PEERS=${SEDEM_PEERS_DIR:-$ROOT/../shared/bench/peers/lammps}
CACHE=${SEDEM_BENCH_CACHE:-$ROOT/bench/.cache}
BUILD=${SEDEM_BUILD_DIR:-$ROOT/build}
RESULTS=${SEDEM_RESULTS_DIR:-$ROOT/bench/results}
N=${SEDEM_BENCH_STEPS:-10000}
R=${SEDEM_BENCH_REPS:-3}
SW=${SEDEM_BENCH_WARMUP:-40000}
WALLS=${SEDEM_BENCH_WALLS:--40,8040}
GEN_NRUN=${SEDEM_GEN_NRUN:-120000}
LMP=${SEDEM_LMP:-lmp}
read -r -a MPIRUN <<<"${SEDEM_MPIRUN:-mpirun --allow-run-as-root}"
SKIP_LAMMPS=0
CALLGRIND=0
CG_STEPS=500
CG_WARMUP=""   # default: the sedem warm-up of the timed runs

while [ $# -gt 0 ]; do
    case "$1" in
        -n|--steps) N=${2:?}; shift 2 ;;
        -r|--reps) R=${2:?}; shift 2 ;;
        --sedem-warmup) SW=${2:?}; shift 2 ;;
        --walls) WALLS=${2:?}; shift 2 ;;
        --skip-lammps) SKIP_LAMMPS=1; shift ;;
        --callgrind) CALLGRIND=1; shift ;;
        --callgrind-steps) CG_STEPS=${2:?}; shift 2 ;;
        --callgrind-warmup) CG_WARMUP=${2:?}; shift 2 ;;
        --results-dir) RESULTS=${2:?}; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) usage >&2; die "unknown option $1" ;;
    esac
done
CG_WARMUP=${CG_WARMUP:-$SW}
for v in N R SW CG_STEPS CG_WARMUP GEN_NRUN; do
    [[ ${!v} =~ ^[0-9]+$ ]] || die "$v must be a non-negative integer, got '${!v}'"
done
[ "$N" -gt 0 ] && [ "$R" -gt 0 ] || die "steps and reps must be > 0"
[[ $WALLS =~ ^-?[0-9.]+,-?[0-9.]+$ ]] || die "--walls wants XL,XR, got '$WALLS'"
WALL_L=${WALLS%,*}
WALL_R=${WALLS#*,}

# ---- 1. build ---------------------------------------------------------------------------------
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    log "configuring $BUILD"
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
btype=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD/CMakeCache.txt")
case "$btype" in Release|RelWithDebInfo) ;; *) log "WARNING: $BUILD has CMAKE_BUILD_TYPE='$btype', not Release" ;; esac
log "building bench_scene_a in $BUILD"
cmake --build "$BUILD" --target bench_scene_a -j 2 >&2 || die "build failed"
BIN=$BUILD/bench/bench_scene_a
[ -x "$BIN" ] || die "$BIN missing after the build (SEDEM_BUILD_BENCH off?)"

# ---- 2. the LAMMPS packing ---------------------------------------------------------------------
mkdir -p "$CACHE"
CACHE=$(cd "$CACHE" && pwd)
need_lammps=$(( SKIP_LAMMPS == 0 ? 1 : 0 ))
if [ ! -f "$CACHE/settled.restart" ] || [ ! -f "$CACHE/settled_full.dump" ] || [ "$need_lammps" = 1 ]; then
    command -v "$LMP" >/dev/null || die "LAMMPS ($LMP) not found: apt-get install lammps"
    [ -f "$PEERS/in.gen2d" ] && [ -f "$PEERS/in.bench2d" ] || die "peer scene not found in $PEERS (set SEDEM_PEERS_DIR)"
fi
if [ ! -f "$CACHE/settled.restart" ]; then
    log "no packing in $CACHE: generating it with LAMMPS (in.gen2d, nrun $GEN_NRUN, 2 ranks; ~2 min for 120000)"
    gen=$(mktemp -d "$CACHE/gen.XXXXXX")
    (cd "$gen" && "${MPIRUN[@]}" -np 2 "$LMP" -in "$PEERS/in.gen2d" -var nrun "$GEN_NRUN" \
        -log log.gen2d -screen none) || { tail -20 "$gen/log.gen2d" >&2 || true; die "packing generation failed (see $gen)"; }
    [ -f "$gen/settled.restart" ] && [ -f "$gen/settled.dump" ] || die "in.gen2d wrote no settled.restart/settled.dump (see $gen)"
    mv "$gen/log.gen2d" "$CACHE/log.gen2d"
    mv "$gen/settled.dump" "$CACHE/settled.dump"
    mv "$gen/settled.restart" "$CACHE/settled.restart"   # last: its presence marks a complete packing
    rm -rf "$gen"
    rm -f "$CACHE/settled_full.dump"
fi
if [ ! -f "$CACHE/settled_full.dump" ] || [ "$CACHE/settled.restart" -nt "$CACHE/settled_full.dump" ]; then
    log "writing full-precision dump settled_full.dump from settled.restart"
    conv=$(mktemp -d "$CACHE/conv.XXXXXX")
    ln -s "$CACHE/settled.restart" "$conv/settled.restart"
    cat >"$conv/in.todump" <<'EOF'
# settled.restart -> settled_full.dump: the same atoms as in.gen2d's write_dump, at full precision
read_restart    settled.restart
write_dump      all custom settled_full.dump id x y vx vy radius mass modify sort id format float %.17g
EOF
    (cd "$conv" && "$LMP" -in in.todump -log log.todump -screen none) || { cat "$conv/log.todump" >&2 || true; die "dump conversion failed"; }
    mv "$conv/settled_full.dump" "$CACHE/settled_full.dump"
    rm -rf "$conv"
fi
DUMP=$CACHE/settled_full.dump

# ---- 3. the runs -------------------------------------------------------------------------------
STAMP=$(date +%Y-%m-%d-%H%M%S)
LOGS=$CACHE/logs/$STAMP
mkdir -p "$LOGS"
RAW=$LOGS/raw.txt
: >"$RAW"
load_start=$(cut -d' ' -f1-3 /proc/loadavg)

# parse_lammps LOG -> "loop_s ns_per_particle_step contacts_per_disc rebuilds procs" of the timed run
parse_lammps() {
    awk -v want="$N" '
        /^BENCH_START/ { timed = 1 }
        timed && $1 == "Step" { col = 0; for (i = 1; i <= NF; ++i) if ($i == "c_cnave") col = i; next }
        timed && col && $1 ~ /^[0-9]+$/ && NF >= col { cn = $col }
        /^Loop time of/ { if (++nl == 2) { loop = $4; procs = $6; steps = $9; atoms = $12 } }
        /^Neighbor list builds =/ { if (++nb == 2) reb = $5 }
        END {
            if (nl < 2 || steps != want) { print "ERROR"; exit 1 }
            printf "%s %.3f %s %s %s\n", loop, 1e9 * loop / (steps * atoms), cn, reb, procs
        }' "$1"
}
# field KEY LINE -> value of KEY=value in a SEDEM_BENCH line
field() { tr ' ' '\n' <<<"$2" | sed -n "s/^$1=//p"; }

for c in L1 L2 S1 S2 R1; do eval "NS_$c=(); S_$c=(); C_$c=(); B_$c=()"; done

run_lammps() {  # run_lammps NP REP
    local np=$1 rep=$2 lg=$LOGS/lammps-np$1-rep$2.log out
    local cmd=("$LMP" -in "$PEERS/in.bench2d" -var N "$N" -var pstyle hooke -log "$lg" -screen none)
    [ "$np" -gt 1 ] && cmd=("${MPIRUN[@]}" -np "$np" "${cmd[@]}")
    (cd "$CACHE" && "${cmd[@]}") >"$LOGS/lammps-np$np-rep$rep.out" 2>&1 \
        || { tail -20 "$lg" "$LOGS/lammps-np$np-rep$rep.out" >&2 || true; die "LAMMPS np $np failed"; }
    out=$(parse_lammps "$lg") || die "could not parse the timed Loop time from $lg"
    echo "LAMMPS_BENCH ranks=$np rep=$rep loop=${out%% *} $(awk '{printf "ns_per_particle_step=%s contacts_per_disc=%s rebuilds=%s", $2, $3, $4}' <<<"$out")" >>"$RAW"
    echo "$out"
}
run_sedem() {  # run_sedem THREADS REP [--rotation]
    local t=$1 rep=$2 extra=${3:-} line tag=t$1${3:+-rot}
    "$BIN" --dump "$DUMP" --steps "$N" --warmup "$SW" --threads "$t" --wall-left "$WALL_L" --wall-right "$WALL_R" $extra \
        >"$LOGS/sedem-$tag-rep$rep.out" 2>"$LOGS/sedem-$tag-rep$rep.err" \
        || { cat "$LOGS/sedem-$tag-rep$rep.err" >&2; die "sedem $t threads $extra failed"; }
    line=$(grep '^SEDEM_BENCH ' "$LOGS/sedem-$tag-rep$rep.out") || die "no SEDEM_BENCH line from sedem"
    echo "$line rep=$rep" >>"$RAW"
    echo "$line"
}

log "Scene A: $N timed steps, $R repetitions; logs in $LOGS"
for ((rep = 1; rep <= R; ++rep)); do
    if [ "$SKIP_LAMMPS" = 0 ]; then
        for np in 1 2; do
            o=$(run_lammps "$np" "$rep"); read -r s ns cn rb _ <<<"$o"
            eval "NS_L$np+=(\"\$ns\"); S_L$np+=(\"\$s\"); C_L$np+=(\"\$cn\"); B_L$np+=(\"\$rb\")"
            log "rep $rep/$R  LAMMPS $np rank(s):  $ns ns/particle-step  (loop $s s, $cn contacts/disc, $rb rebuilds)"
        done
    fi
    for t in 1 2; do
        l=$(run_sedem "$t" "$rep")
        ns=$(field ns_per_particle_step "$l"); s=$(field seconds "$l"); cn=$(field contacts_per_disc "$l"); rb=$(field rebuilds "$l")
        eval "NS_S$t+=(\"\$ns\"); S_S$t+=(\"\$s\"); C_S$t+=(\"\$cn\"); B_S$t+=(\"\$rb\")"
        log "rep $rep/$R  sedem $t thread(s):   $ns ns/particle-step  (timed $s s, $cn contacts/disc, $rb rebuilds)"
    done
    # The rotation effect on: what LAMMPS's nve/sphere integrates, and what the effect costs.
    l=$(run_sedem 1 "$rep" --rotation)
    ns=$(field ns_per_particle_step "$l"); s=$(field seconds "$l"); cn=$(field contacts_per_disc "$l"); rb=$(field rebuilds "$l")
    NS_R1+=("$ns"); S_R1+=("$s"); C_R1+=("$cn"); B_R1+=("$rb")
    log "rep $rep/$R  sedem 1 thread +rotation: $ns ns/particle-step  (timed $s s, $cn contacts/disc, $rb rebuilds)"
done

CG_LINE=""
CG_PROFILE=""
if [ "$CALLGRIND" = 1 ]; then
    command -v valgrind >/dev/null || die "--callgrind: valgrind not found"
    # Valgrind 3.19 does not decode AVX-512, which -march=native emits on this machine: count a
    # build for x86-64-v3 (AVX2, FMA) instead, in its own directory.
    CGBUILD=${SEDEM_CALLGRIND_BUILD_DIR:-$ROOT/build-callgrind}
    if [ ! -f "$CGBUILD/CMakeCache.txt" ]; then
        log "configuring $CGBUILD (x86-64-v3, for valgrind)"
        cmake -S "$ROOT" -B "$CGBUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSEDEM_NATIVE=OFF \
            -DCMAKE_C_FLAGS=-march=x86-64-v3 -DCMAKE_CXX_FLAGS=-march=x86-64-v3 -DSEDEM_BUILD_TESTS=OFF \
            -DSEDEM_BUILD_EXAMPLES=OFF -DSEDEM_BUILD_PYTHON=OFF -DSEDEM_BUILD_FORTRAN=OFF >&2
    fi
    cmake --build "$CGBUILD" --target bench_scene_a -j 2 >&2 || die "callgrind build failed"
    CGBIN=$CGBUILD/bench/bench_scene_a
    cgout=$LOGS/callgrind.out
    if "$CGBIN" --help | grep -q '^callgrind client requests: yes'; then
        # Warm-up runs uninstrumented (~5x slower than native); only the timed steps are counted.
        cgmode=(--instr-atstart=no)
    else
        # No client requests compiled in: instrument everything, collect only inside the timed
        # function (the warm-up then runs at full callgrind slowness).
        cgmode=(--collect-atstart=no --toggle-collect=scene_a_timed_steps)
    fi
    log "callgrind: sedem 1 thread, $CG_WARMUP warm-up + $CG_STEPS counted steps (${cgmode[*]}; slow)"
    valgrind --tool=callgrind --callgrind-out-file="$cgout" "${cgmode[@]}" \
        "$CGBIN" --dump "$DUMP" --steps "$CG_STEPS" --warmup "$CG_WARMUP" --threads 1 \
        --wall-left "$WALL_L" --wall-right "$WALL_R" >"$LOGS/callgrind.stdout" 2>"$LOGS/callgrind.stderr" \
        || { tail -20 "$LOGS/callgrind.stderr" >&2; die "callgrind run failed"; }
    ir=$(sed -n 's/^==[0-9]*== Collected : *\([0-9]*\).*/\1/p' "$LOGS/callgrind.stderr" | tail -1)
    [ -n "$ir" ] && [ "$ir" -gt 0 ] || die "no instructions collected (see $LOGS/callgrind.stderr)"
    l=$(grep '^SEDEM_BENCH ' "$LOGS/callgrind.stdout")
    discs=$(field discs "$l"); cgreb=$(field rebuilds "$l")
    irps=$(awk -v ir="$ir" -v d="$discs" -v s="$CG_STEPS" 'BEGIN { printf "%.1f", ir / (d * s) }')
    CG_LINE="callgrind, sedem 1 thread: $irps instructions per particle-step ($ir Ir in $CG_STEPS steps x $discs discs after $CG_WARMUP warm-up steps; $cgreb rebuilds counted)"
    echo "CALLGRIND_BENCH ir=$ir discs=$discs steps=$CG_STEPS warmup=$CG_WARMUP rebuilds=$cgreb ir_per_particle_step=$irps" >>"$RAW"
    if command -v callgrind_annotate >/dev/null; then
        CG_PROFILE=$(callgrind_annotate --inclusive=yes "$cgout" 2>/dev/null \
            | grep -E '_omp_fn|rebuild|sedem_step' | sed -E 's/ \[[^]]*\]$//; s/\?\?\?://; s/sedem::Simulation:://g' | head -8 || true)
    fi
fi

# ---- 4. the table ------------------------------------------------------------------------------
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { if (NR == 0) print "nan"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
minmax() { printf '%s\n' "$@" | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%s-%s", lo, hi }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b + 0 > 0 && a + 0 > 0) printf "%.2f", a / b; else print "n/a" }'; }

row() {  # row LABEL NS[] S[] C[] B[]
    local label=$1; local -n ns=$2 s=$3 c=$4 b=$5
    [ "${#ns[@]}" -gt 0 ] || return 0
    printf '%-32s %8.1f  %-15s %9.3f  %8s  %8s\n' "$label" "$(median "${ns[@]}")" "$(minmax "${ns[@]}")" \
        "$(median "${s[@]}")" "$(median "${c[@]}")" "$(median "${b[@]}")"
}

mL1=$( [ ${#NS_L1[@]} -gt 0 ] && median "${NS_L1[@]}" || echo 0)
mL2=$( [ ${#NS_L2[@]} -gt 0 ] && median "${NS_L2[@]}" || echo 0)
mS1=$(median "${NS_S1[@]}")
mS2=$(median "${NS_S2[@]}")
lmpver=$(sed -n '1s/^LAMMPS (\(.*\))$/\1/p' "$LOGS/lammps-np1-rep1.log" 2>/dev/null || true)
rev=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$ROOT" diff --quiet HEAD -- lib include 2>/dev/null || rev="$rev+uncommitted lib/include changes"
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
mkdir -p "$RESULTS"
OUT=$RESULTS/scene_a-$STAMP.txt
{
    echo "Scene A kernel benchmark: settled pile of $(field discs "$(grep -m1 '^SEDEM_BENCH ' "$RAW")") discs, $N timed steps, median of $R interleaved repetitions"
    echo "date $(date '+%Y-%m-%d %H:%M:%S %Z'), host $(hostname), $(nproc) cores: $cpu"
    echo "sedem $rev ($btype); LAMMPS: ${lmpver:-skipped} (gran/hooke/history, newton off)"
    echo "load average at start $load_start, at end $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "sedem: full-precision dump of the LAMMPS packing, $SW warm-up steps (LAMMPS: 500 from its restart),"
    echo "       side walls at x = $WALL_L, $WALL_R m instead of LAMMPS's periodic x over [0, 8000] m; no rotation unless stated"
    echo
    printf '%-32s %8s  %-15s %9s  %8s  %8s\n' "configuration" "ns/p-s" "min-max" "timed s" "cont/disc" "rebuilds"
    row "LAMMPS gran/hooke/history 1 rank" NS_L1 S_L1 C_L1 B_L1
    row "LAMMPS gran/hooke/history 2 rank" NS_L2 S_L2 C_L2 B_L2
    row "sedem 1 thread" NS_S1 S_S1 C_S1 B_S1
    row "sedem 2 threads" NS_S2 S_S2 C_S2 B_S2
    row "sedem 1 thread, rotation on" NS_R1 S_R1 C_R1 B_R1
    echo
    echo "LAMMPS/sedem at 1 worker:  $(ratio "$mL1" "$mS1")   (> 1: sedem faster)"
    echo "LAMMPS/sedem at 2 workers: $(ratio "$mL2" "$mS2")"
    echo "sedem 2-thread speed-up:   $(ratio "$mS1" "$mS2")   (LAMMPS 2-rank speed-up: $(ratio "$mL1" "$mL2"))"
    mR1=$(median "${NS_R1[@]}")
    echo "LAMMPS/sedem with rotation on both sides, 1 worker: $(ratio "$mL1" "$mR1"); cost of the rotation effect: $(ratio "$mR1" "$mS1")x"
    if [ -n "$CG_LINE" ]; then
        echo "$CG_LINE"
        [ -z "$CG_PROFILE" ] || { echo "  inclusive Ir of the counted steps:"; sed 's/^/  /' <<<"$CG_PROFILE"; }
    fi
    echo
    echo "ns/p-s = 1e9 * timed seconds / (discs * steps); cont/disc = 2 * disc-disc contacts / discs at the end"
    echo "(LAMMPS: compute contact/atom average); rebuilds = neighbour-list builds during the timed steps."
    echo
    echo "raw runs (logs in $LOGS):"
    cat "$RAW"
} | tee "$OUT"
log "wrote $OUT"
