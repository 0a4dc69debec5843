#!/usr/bin/env python3
"""Every figure of the performance issue with one command:

    .venv/bin/python bench/perf.py              # ~10 min on the 2-core machine (more the first time: four builds); run it alone
    .venv/bin/python bench/perf.py --quick      # a few minutes, fewer steps and repetitions

1. Scene A against LAMMPS (bench/run_scene_a.sh: sedem 1 and 2 threads, LAMMPS 1 and 2 ranks,
   rotation on); its instructions per particle-step are counted in 2.
2. Effects that are off cost nothing: Scene A's loop in the normal build (every effect compiled in,
   all but viscous damping off) against a build with only viscous damping compiled in
   (SEDEM_COMPILED_EFFECTS=4): callgrind instruction counts and interleaved timings.
3. The N sweep: a packed layer (bench_scene_a --layer) from 5,000 to 1,000,000 discs on 1 and 2
   threads; ns per particle-step, bytes per disc, contacts per disc.
4. Experiment wall times: the rows of bench/results/experiment_times.csv, which
   bench/experiment_times.sh appends (hours; --experiments runs them first).

Prints a table, and writes it with a CSV and a plot to bench/results/perf-<date>-<time>.{txt,csv,png}.
Timings are wall time of the timed steps only; every configuration is repeated and interleaved
with the others, and the table gives medians (with the min-max range).
"""
import argparse
import csv
import datetime
import os
import re
import shlex
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CACHE = os.environ.get("SEDEM_BENCH_CACHE", os.path.join(ROOT, "bench", ".cache"))
RESULTS = os.environ.get("SEDEM_RESULTS_DIR", os.path.join(ROOT, "bench", "results"))
MAIN_BUILD = os.environ.get("SEDEM_BUILD_DIR", os.path.join(ROOT, "build"))
BENCH_BUILDS = os.path.join(ROOT, "build-bench")
EFFECTS_MIN = 4  # SEDEM_EFFECT_VISCOUS_DAMPING: all that Scene A runs
VALGRIND_FLAGS = ["-DSEDEM_NATIVE=OFF", "-DCMAKE_C_FLAGS=-march=x86-64-v3", "-DCMAKE_CXX_FLAGS=-march=x86-64-v3"]
LEAN = ["-DSEDEM_BUILD_TESTS=OFF", "-DSEDEM_BUILD_EXAMPLES=OFF", "-DSEDEM_BUILD_PYTHON=OFF", "-DSEDEM_BUILD_FORTRAN=OFF"]


def log(*a):
    print("perf:", *a, file=sys.stderr, flush=True)


def run(cmd, **kw):
    log("$", " ".join(shlex.quote(str(c)) for c in cmd))
    return subprocess.run([str(c) for c in cmd], check=True, **kw)


def build(dirname, flags):
    """Configure (once) and build bench_scene_a in build-bench/<dirname>; returns the binary."""
    d = os.path.join(BENCH_BUILDS, dirname)
    if not os.path.exists(os.path.join(d, "CMakeCache.txt")):
        run(["cmake", "-S", ROOT, "-B", d, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"] + LEAN + flags,
            stdout=subprocess.DEVNULL)
    run(["cmake", "--build", d, "--target", "bench_scene_a", "-j", "2"], stdout=subprocess.DEVNULL)
    return os.path.join(d, "bench", "bench_scene_a")


def fields(line):
    return dict(kv.split("=", 1) for kv in line.split()[1:] if "=" in kv)


def bench(binary, args, threads):
    """One bench_scene_a run: its SEDEM_BENCH fields plus the child's peak RSS (KB)."""
    cmd = [binary] + [str(a) for a in args] + ["--threads", str(threads)]
    env = dict(os.environ)
    env.pop("OMP_WAIT_POLICY", None)  # the default: spin briefly at barriers, as MPI ranks poll
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    out, err = p.communicate()
    if p.returncode != 0:
        raise SystemExit(f"perf: {' '.join(cmd)} failed:\n{err[-2000:]}")
    line = next(l for l in out.splitlines() if l.startswith("SEDEM_BENCH "))
    return fields(line)


def bench_rss(binary, args, threads):
    """As bench(), also measuring the peak resident set of the run (KB) through wait4."""
    cmd = [binary] + [str(a) for a in args] + ["--threads", str(threads)]
    env = dict(os.environ)
    env.pop("OMP_WAIT_POLICY", None)
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        os.dup2(w, 1)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
        os.execvpe(cmd[0], cmd, env)
    os.close(w)
    with os.fdopen(r) as f:
        out = f.read()
    _, status, ru = os.wait4(pid, 0)
    if status != 0:
        raise SystemExit(f"perf: {' '.join(cmd)} failed (status {status})")
    line = next(l for l in out.splitlines() if l.startswith("SEDEM_BENCH "))
    got = fields(line)
    got["max_rss_kb"] = str(ru.ru_maxrss)
    return got


def callgrind(binary, args, tag, logs):
    """Instructions counted by callgrind in the timed steps (client requests: warm-up uncounted)."""
    out = os.path.join(logs, f"callgrind.{tag}.out")
    p = subprocess.run(["valgrind", "--tool=callgrind", "--instr-atstart=no", f"--callgrind-out-file={out}", binary]
                       + [str(a) for a in args] + ["--threads", "1"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"perf: callgrind {tag} failed:\n{p.stderr[-2000:]}")
    ir = [int(m) for m in re.findall(r"Collected : (\d+)", p.stderr)]
    line = next(l for l in p.stdout.splitlines() if l.startswith("SEDEM_BENCH "))
    f = fields(line)
    return ir[-1], f


def med(v):
    return statistics.median(v)


def settled_state(binary, dump):
    """Scene A's pile settled by sedem (40,000 steps), cached: saves every later run its warm-up."""
    path = os.path.join(CACHE, "settled_sedem.dump")
    if not os.path.exists(path) or os.path.getmtime(path) < os.path.getmtime(dump):
        log("settling Scene A with sedem for the effects runs (40,000 steps, ~1 min)")
        run([binary, "--dump", dump, "--warmup", "40000", "--steps", "1", "--threads", "2", "--write-state", path],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer steps and repetitions (minutes, noisier)")
    ap.add_argument("--reps", type=int, default=None, help="repetitions of every timing (default 3, quick 1)")
    ap.add_argument("--sizes", default="5000,20000,100000,300000,1000000", help="discs of the N sweep")
    ap.add_argument("--skip-scene-a", action="store_true")
    ap.add_argument("--skip-effects", action="store_true")
    ap.add_argument("--skip-sweep", action="store_true")
    ap.add_argument("--experiments", action="store_true",
                    help="first run bench/experiment_times.sh for Exp 1 at paper scale (factor 0.5) and the "
                         "five half-resolution scenes on 2 threads (hours)")
    a = ap.parse_args()
    reps = a.reps or (1 if a.quick else 3)
    stamp = datetime.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    logs = os.path.join(CACHE, "logs", "perf-" + stamp)
    os.makedirs(logs, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    rows = []  # (section, configuration, threads, discs, value, unit, note)
    text = []

    def emit(s=""):
        print(s, flush=True)
        text.append(s)

    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    emit(f"sedem performance, {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, commit {commit}")
    emit(f"machine: {os.cpu_count()} cores, {cpu}; load average at start {os.getloadavg()[0]:.2f}")
    emit(f"medians of {reps} interleaved repetitions (min-max in brackets); ns/p-s = wall ns per disc per step")

    # ---- 1. Scene A against LAMMPS --------------------------------------------------------------
    if not a.skip_scene_a:
        steps = 2000 if a.quick else 10000
        # No --callgrind here: under valgrind its 40,000-step warm-up from the LAMMPS packing takes
        # over 18 minutes; section 2 counts Scene A's instructions from the sedem-settled pile.
        cmd = ["bash", os.path.join(ROOT, "bench", "run_scene_a.sh"), "-n", str(steps), "-r", str(reps),
               "--results-dir", logs]
        run(cmd, stdout=subprocess.DEVNULL)
        out = sorted(f for f in os.listdir(logs) if f.startswith("scene_a-"))[-1]
        raw = open(os.path.join(logs, out)).read().splitlines()
        lmp = {1: [], 2: []}
        sd = {(1, 0): [], (2, 0): [], (1, 1): []}
        for l in raw:
            if l.startswith("LAMMPS_BENCH "):
                f = fields(l)
                lmp[int(f["ranks"])].append(float(f["ns_per_particle_step"]))
            elif l.startswith("SEDEM_BENCH "):
                f = fields(l)
                sd[(int(f["threads"]), int(f["rotation"]))].append(float(f["ns_per_particle_step"]))
        emit()
        emit(f"1. Scene A: 20,000 settled discs, {steps} timed steps (bench/run_scene_a.sh; its report: {out})")
        emit(f"   {'configuration':34s} {'ns/p-s':>8s}  range")
        for label, v, th in [("LAMMPS gran/hooke/history, 1 rank", lmp[1], 1),
                             ("LAMMPS gran/hooke/history, 2 ranks", lmp[2], 2),
                             ("sedem, 1 thread", sd[(1, 0)], 1), ("sedem, 2 threads", sd[(2, 0)], 2),
                             ("sedem, 1 thread, rotation on", sd[(1, 1)], 1)]:
            if v:
                emit(f"   {label:34s} {med(v):8.1f}  [{min(v):.1f}-{max(v):.1f}]")
                rows.append(("scene_a", label, th, 20000, med(v), "ns/particle-step", f"min {min(v):.2f} max {max(v):.2f}"))
        if lmp[1] and sd[(1, 0)]:
            r1 = med(lmp[1]) / med(sd[(1, 0)])
            emit(f"   LAMMPS/sedem, 1 worker:  {r1:.2f}x   (target >= 6, i.e. <= 15 ns/p-s)")
            rows.append(("scene_a", "LAMMPS/sedem 1 worker", 1, 20000, r1, "ratio", ""))
        if lmp[2] and sd[(2, 0)]:
            r2 = med(lmp[2]) / med(sd[(2, 0)])
            emit(f"   LAMMPS/sedem, 2 workers: {r2:.2f}x")
            rows.append(("scene_a", "LAMMPS/sedem 2 workers", 2, 20000, r2, "ratio", ""))
        if sd[(1, 0)] and sd[(2, 0)]:
            s2 = med(sd[(1, 0)]) / med(sd[(2, 0)])
            l2 = med(lmp[1]) / med(lmp[2]) if lmp[1] and lmp[2] else float("nan")
            emit(f"   sedem 2-thread speed-up: {s2:.2f}   (target >= 1.85; LAMMPS 2-rank: {l2:.2f})")
            rows.append(("scene_a", "sedem 2-thread speed-up", 2, 20000, s2, "ratio", ""))
        emit("   instructions per particle-step: section 2 (callgrind, from the sedem-settled pile)")

    # ---- 2. effects off cost nothing --------------------------------------------------------------
    if not a.skip_effects:
        dump = os.path.join(CACHE, "settled_full.dump")
        if not os.path.exists(dump):
            raise SystemExit(f"perf: {dump} missing: run bench/run_scene_a.sh once (it generates the packing)")
        full = build("native-all", [])
        lean = build(f"native-effects{EFFECTS_MIN}", [f"-DSEDEM_COMPILED_EFFECTS={EFFECTS_MIN}"])
        cg_full = build("valgrind-all", VALGRIND_FLAGS)
        cg_lean = build(f"valgrind-effects{EFFECTS_MIN}", VALGRIND_FLAGS + [f"-DSEDEM_COMPILED_EFFECTS={EFFECTS_MIN}"])
        state = settled_state(full, dump)
        cg_args = ["--dump", state, "--warmup", "300", "--steps", "100" if a.quick else "300"]
        ir_full, f_full = callgrind(cg_full, cg_args, "all", logs)
        ir_lean, f_lean = callgrind(cg_lean, cg_args, f"effects{EFFECTS_MIN}", logs)
        n_cg = int(cg_args[-1]) * 20000
        t_args = ["--dump", state, "--warmup", "500", "--steps", "1000" if a.quick else "3000"]
        t_full, t_lean = [], []
        for _ in range(max(reps, 3) + (0 if a.quick else 2)):
            t_full.append(float(bench(full, t_args, 1)["ns_per_particle_step"]))
            t_lean.append(float(bench(lean, t_args, 1)["ns_per_particle_step"]))
        emit()
        emit("2. Effects that are off: Scene A (viscous damping only) with every effect compiled in against")
        emit(f"   only viscous damping compiled in (SEDEM_COMPILED_EFFECTS={EFFECTS_MIN}); from the sedem-settled pile")
        emit(f"   callgrind instructions per particle-step: all compiled in {ir_full / n_cg:.2f}, "
             f"compiled out {ir_lean / n_cg:.2f}  (ratio {ir_full / ir_lean:.4f})")
        emit(f"   1 thread ns/p-s: all compiled in {med(t_full):.2f} [{min(t_full):.1f}-{max(t_full):.1f}], "
             f"compiled out {med(t_lean):.2f} [{min(t_lean):.1f}-{max(t_lean):.1f}]  "
             f"(ratio {med(t_full) / med(t_lean):.3f}; target within 3%)")
        rows += [("effects_off", "all effects compiled in, callgrind", 1, 20000, ir_full / n_cg, "instructions/particle-step", ""),
                 ("effects_off", "viscous only compiled in, callgrind", 1, 20000, ir_lean / n_cg, "instructions/particle-step", ""),
                 ("effects_off", "all effects compiled in", 1, 20000, med(t_full), "ns/particle-step", ""),
                 ("effects_off", "viscous only compiled in", 1, 20000, med(t_lean), "ns/particle-step", ""),
                 ("effects_off", "time ratio compiled in / out", 1, 20000, med(t_full) / med(t_lean), "ratio", "")]

    # ---- 3. N sweep -------------------------------------------------------------------------------
    sweep = {}
    if not a.skip_sweep:
        binary = os.path.join(BENCH_BUILDS, "native-all", "bench", "bench_scene_a")
        if not os.path.exists(binary):
            binary = build("native-all", [])
        sizes = [int(s) for s in a.sizes.split(",")]
        work = 2e7 if a.quick else 1e8  # particle-steps per timed run
        got = {}
        for _ in range(reps):
            for n in sizes:
                for th in (1, 2):
                    steps = max(100, int(work / n))
                    f = bench_rss(binary, ["--layer", n, "--warmup", 20, "--steps", steps], th)
                    got.setdefault((n, th), []).append(f)
        emit()
        emit("3. N sweep: packed layer (62 rows, r 10 m, Scene A's material; bench_scene_a --layer N)")
        emit(f"   {'discs':>9s} {'1 thread':>9s} {'2 threads':>10s} {'speed-up':>9s} {'cont/disc':>9s} "
             f"{'B/disc':>7s} {'B/contact':>9s} {'max RSS MB':>10s} {'rebuilds':>8s}")
        for n in sizes:
            t1 = [float(f["ns_per_particle_step"]) for f in got[(n, 1)]]
            t2 = [float(f["ns_per_particle_step"]) for f in got[(n, 2)]]
            f = got[(n, 1)][-1]
            cpd = float(f["contacts_per_disc"])
            bpd = float(f["bytes_per_disc"])
            rss = max(int(g["max_rss_kb"]) for g in got[(n, 1)]) / 1024
            reb = max(int(g["rebuilds"]) for g in got[(n, 1)] + got[(n, 2)])
            sweep[n] = (med(t1), med(t2))
            emit(f"   {n:9d} {med(t1):9.1f} {med(t2):10.1f} {med(t1) / med(t2):9.2f} {cpd:9.2f} {bpd:7.0f} "
                 f"{bpd / (cpd / 2):9.0f} {rss:10.0f} {reb:8d}")
            rows += [("sweep", "1 thread", 1, n, med(t1), "ns/particle-step", f"min {min(t1):.2f} max {max(t1):.2f}"),
                     ("sweep", "2 threads", 2, n, med(t2), "ns/particle-step", f"min {min(t2):.2f} max {max(t2):.2f}"),
                     ("sweep", "bytes per disc", 0, n, bpd, "B", "library storage (sedem_diagnostics.memory_bytes)"),
                     ("sweep", "contacts per disc", 0, n, cpd, "", ""),
                     ("sweep", "max RSS", 1, n, rss, "MB", "whole bench process")]
        for th in (1, 2):
            v = [sweep[n][th - 1] for n in sizes]
            spread = max(v) / min(v) - 1
            emit(f"   {th} thread{'s' if th > 1 else ''}: cost per particle-step varies {100 * spread:.1f}% "
                 f"over {sizes[0]:,}-{sizes[-1]:,} discs (target within 15%)")
            rows.append(("sweep", f"spread {th} thread(s)", th, 0, spread, "fraction", "max/min - 1"))
        emit("   B/contact = library bytes per disc / (contacts per disc / 2): all storage charged to contacts")

    # ---- 4. experiment wall times -------------------------------------------------------------------
    if a.experiments:
        for scene, factor in [("exp1_footwall_fault", "0.5"), ("exp1_half_resolution", ""), ("exp2_half_resolution", ""),
                              ("exp3_half_resolution", ""), ("exp4_half_resolution", ""), ("exp5_half_resolution", "")]:
            run(["bash", os.path.join(ROOT, "bench", "experiment_times.sh"), scene, "2"] + ([factor] if factor else []))
    exp_csv = os.path.join(RESULTS, "experiment_times.csv")
    if os.path.exists(exp_csv):
        emit()
        emit("4. Experiments, 500 ka each (bench/experiment_times.sh; rows of bench/results/experiment_times.csv)")
        emit(f"   {'scene':24s} {'factor':>6s} {'threads':>7s} {'discs':>6s} {'steps':>9s} {'wall':>9s} "
             f"{'CPU':>9s} {'commit':>8s}")
        for r in csv.DictReader(open(exp_csv)):
            wall = float(r["wall_s"])
            emit(f"   {r['scene']:24s} {r['time_step_factor']:>6s} {r['threads']:>7s} {r['discs']:>6s} {r['steps']:>9s} "
                 f"{wall / 60:8.1f}m {float(r['cpu_s']) / 60:8.1f}m {r['commit']:>8s}")
            rows.append(("experiments", f"{r['scene']} factor {r['time_step_factor']}", int(r["threads"]),
                         int(r["discs"] or 0), wall, "s wall", f"commit {r['commit']}, {r['date']}"))
        emit("   (target: Exp 1 at paper scale within 15 min on 2 threads)")

    # ---- outputs ----------------------------------------------------------------------------------
    base = os.path.join(RESULTS, "perf-" + stamp)
    with open(base + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["section", "configuration", "threads", "discs", "value", "unit", "note"])
        w.writerows(rows)
    with open(base + ".txt", "w") as f:
        f.write("\n".join(text) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        if sweep:
            ns = sorted(sweep)
            for th, mk in ((1, "o-"), (2, "s-")):
                axes[0].plot(ns, [sweep[n][th - 1] for n in ns], mk, label=f"sedem, {th} thread{'s' if th > 1 else ''}")
            axes[0].set_xscale("log")
            axes[0].set_ylim(bottom=0)
            axes[0].set_xlabel("discs (packed layer)")
            axes[0].set_ylabel("ns per particle-step")
            axes[0].set_title("Cost against N")
            axes[0].legend()
        sa = [r for r in rows if r[0] == "scene_a" and r[5] == "ns/particle-step"]
        if sa:
            axes[1].barh([r[1] for r in sa][::-1], [r[4] for r in sa][::-1], color="0.5")
            axes[1].axvline(15, color="r", ls="--", lw=1, label="target 15 ns")
            axes[1].set_xlabel("ns per particle-step")
            axes[1].set_title("Scene A (20,000 discs)")
            axes[1].legend()
        fig.tight_layout()
        fig.savefig(base + ".png", dpi=110)
    except ImportError:
        log("matplotlib not available: no plot")
    emit()
    emit(f"written: {base}.txt, .csv, .png; logs in {logs}")


if __name__ == "__main__":
    main()
