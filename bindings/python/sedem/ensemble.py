"""Ensembles of scene runs on Dask distributed: seeds crossed (or zipped) with a sweep of scene
keys, each member one ``sedem run`` in its own process and run directory, gathered into one table.

An ensemble file (YAML, docs/ensembles.md)::

    scene: ../examples/scenes/demo.yaml   # the base scene, relative to this file
    out: ../out/ensemble_demo             # member directories go here, relative to this file
    seeds: [1, 2, 3]                      # or {first: 1, count: 3}
    sweep:                                # optional; scene keys as dotted paths (list items by index)
      mode: cross                         # cross (every combination) or zip (side by side)
      keys:
        supply.area_m2_per_ka: [5000, 7500]
        fault.slip_rate.0.rate_m_per_ka: [2, 4]
    threads_per_member: 1                 # OpenMP threads of each member
    checkpoint_every_ka: 10               # members stopped or killed resume from here
    cluster:                              # optional: default an embedded LocalCluster
      scheduler: tcp://host:8786          # an existing Dask scheduler, or
      jobqueue: {kind: slurm, jobs: 4, cores: 2, memory: 4GB, walltime: "02:00:00"}

``python -m sedem.ensemble FILE`` (or ``sedem ensemble FILE``) runs it: a member whose run file
says ``completed`` is skipped; one that was stopped or killed resumes from its checkpoint; one
that fails is reported with its error while the rest go on; Ctrl-C stops every member cleanly
(each writes a checkpoint). Results: ``OUT/ensemble.csv`` and ``OUT/ensemble.h5`` (a row per
member and snapshot), ``OUT/summary.csv`` (mean and spread over the seeds of each sweep point and
time), ``OUT/members.csv`` (each member's seed and sweep values: any member re-runs alone with
``sedem run OUT/NAME/scene.yaml``, bit for bit), and with ``--plot MEASURE`` a figure.

The library itself knows nothing of Dask: this module drives the ``sedem`` command.
"""
import argparse
import copy
import csv
import itertools
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field

import numpy as np

__all__ = ["EnsembleSpec", "Member", "load_spec", "members", "run_ensemble", "gather", "main"]

#: the numeric measures of a snapshot gathered into the table (docs/analysis.md)
MEASURES = ("discs", "discs_lost", "shoreline_x_m", "brink_x_m", "brink_z_m", "toe_x_m", "front_height_m",
            "foreset_dip_deg", "failure_depth_m", "failure_depth_fraction")


class EnsembleError(ValueError):
    """A bad ensemble file: the message names the file and the key."""


@dataclass
class EnsembleSpec:
    path: str                       # the ensemble file
    scene_path: str
    out: str
    seeds: list
    keys: list                      # sweep key paths, in the file's order
    points: list                    # one tuple of values per sweep point
    threads_per_member: int = 1
    checkpoint_every_ka: float = 10.0
    cluster: dict = field(default_factory=dict)


@dataclass
class Member:
    name: str
    point: int
    seed: int
    values: tuple
    directory: str


def _yaml():
    import yaml  # PyYAML, in the project's .venv

    return yaml


def load_spec(path):
    """Read and check an ensemble file (EnsembleError naming the problem)."""
    yaml = _yaml()
    path = os.fspath(path)
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise EnsembleError(f"{path}: cannot read the ensemble file: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise EnsembleError(f"{path}: not YAML: {e}") from None
    if not isinstance(doc, dict):
        raise EnsembleError(f"{path}: an ensemble file is a mapping (scene, out, seeds, sweep, ...)")
    known = {"scene", "out", "seeds", "sweep", "threads_per_member", "checkpoint_every_ka", "cluster"}
    for k in doc:
        if k not in known:
            raise EnsembleError(f"{path}: unknown key '{k}' (known: {', '.join(sorted(known))})")
    base = os.path.dirname(os.path.abspath(path))

    def rel(key):
        if not isinstance(doc.get(key), str) or not doc[key]:
            raise EnsembleError(f"{path}: '{key}' must be a path")
        return os.path.normpath(os.path.join(base, doc[key]))

    scene, out = rel("scene"), rel("out")
    if not os.path.isfile(scene):
        raise EnsembleError(f"{path}: scene '{scene}' is not a file")
    seeds = doc.get("seeds", [1])
    if isinstance(seeds, dict):
        if set(seeds) != {"first", "count"}:
            raise EnsembleError(f"{path}: seeds as a mapping takes 'first' and 'count'")
        seeds = list(range(int(seeds["first"]), int(seeds["first"]) + int(seeds["count"])))
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and s >= 0 for s in seeds):
        raise EnsembleError(f"{path}: seeds must be a non-empty list of integers >= 0 (or {{first, count}})")
    if len(set(seeds)) != len(seeds):
        raise EnsembleError(f"{path}: seeds must not repeat")
    sweep = doc.get("sweep") or {}
    if not isinstance(sweep, dict) or set(sweep) - {"mode", "keys"}:
        raise EnsembleError(f"{path}: sweep takes 'mode' and 'keys'")
    mode = sweep.get("mode", "cross")
    table = sweep.get("keys") or {}
    if mode not in ("cross", "zip"):
        raise EnsembleError(f"{path}: sweep.mode must be cross or zip, got '{mode}'")
    if not isinstance(table, dict) or not all(isinstance(v, list) and v for v in table.values()):
        raise EnsembleError(f"{path}: sweep.keys maps scene key paths to non-empty lists of values")
    keys = list(table)
    if mode == "zip" and len({len(v) for v in table.values()}) > 1:
        raise EnsembleError(f"{path}: sweep.mode zip needs lists of one length, got "
                            + ", ".join(f"{k}: {len(v)}" for k, v in table.items()))
    if not keys:
        points = [()]
    elif mode == "cross":
        points = list(itertools.product(*table.values()))
    else:
        points = list(zip(*table.values()))
    threads = doc.get("threads_per_member", 1)
    if not isinstance(threads, int) or not 1 <= threads <= 1024:
        raise EnsembleError(f"{path}: threads_per_member must be an integer in [1, 1024]")
    every = doc.get("checkpoint_every_ka", 10.0)
    if not isinstance(every, (int, float)) or not math.isfinite(every) or every < 0:
        raise EnsembleError(f"{path}: checkpoint_every_ka must be a finite number >= 0 (0: only when stopped)")
    cluster = doc.get("cluster") or {}
    if not isinstance(cluster, dict) or set(cluster) - {"scheduler", "jobqueue", "workers"}:
        raise EnsembleError(f"{path}: cluster takes 'scheduler', 'jobqueue' or 'workers'")
    if "scheduler" in cluster and "jobqueue" in cluster:
        raise EnsembleError(f"{path}: cluster names a scheduler or a jobqueue, not both")
    spec = EnsembleSpec(path, scene, out, seeds, keys, points, threads, float(every), cluster)
    # Every key must exist in the base scene: a typo would otherwise sweep nothing.
    with open(scene) as f:
        text = yaml.safe_load(f)
    for k in keys:
        try:
            _set(copy.deepcopy(text), k, table[k][0])
        except (KeyError, IndexError, TypeError):
            raise EnsembleError(f"{path}: sweep key '{k}' is not a key of the scene {scene}") from None
    return spec


def _set(doc, dotted, value):
    """Set a dotted path (mapping keys, list indices) in a parsed YAML document; the last key must
    exist (KeyError / IndexError otherwise), so a sweep cannot add keys by mistake."""
    parts = dotted.split(".")
    node = doc
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        if last not in node:
            raise KeyError(last)
        node[last] = value


def members(spec):
    """The members of an ensemble: every sweep point with every seed, named pNNN-seedS."""
    out = []
    for p, values in enumerate(spec.points):
        for s in spec.seeds:
            name = f"p{p:03d}-seed{s}"
            out.append(Member(name, p, s, tuple(values), os.path.join(spec.out, name)))
    return out


def write_member_scenes(spec, ms):
    """Each member's scene.yaml (the base scene with its seed and sweep values), and members.csv."""
    yaml = _yaml()
    with open(spec.scene_path) as f:
        base = yaml.safe_load(f)
    os.makedirs(spec.out, exist_ok=True)
    for m in ms:
        doc = copy.deepcopy(base)
        doc["seed"] = m.seed
        doc["threads"] = spec.threads_per_member
        for k, v in zip(spec.keys, m.values):
            _set(doc, k, v)
        os.makedirs(m.directory, exist_ok=True)
        text = (f"# ensemble member {m.name} of {spec.path}: seed {m.seed}"
                + "".join(f", {k} = {v}" for k, v in zip(spec.keys, m.values)) + "\n"
                + yaml.safe_dump(doc, sort_keys=False))
        target = os.path.join(m.directory, "scene.yaml")
        old = open(target).read() if os.path.exists(target) else None
        if old != text:  # an unchanged scene keeps a finished member finished
            with open(target, "w") as f:
                f.write(text)
    with open(os.path.join(spec.out, "members.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["member", "point", "seed"] + spec.keys)
        for m in ms:
            w.writerow([m.name, m.point, m.seed] + list(m.values))


def run_status(directory):
    """The status attribute of a member's run file ('' if it has none)."""
    path = os.path.join(directory, "run.h5")
    if not os.path.exists(path):
        return ""
    try:
        import h5py

        with h5py.File(path, "r") as f:
            st = f["run"].attrs.get("status", "")
            return st.decode() if isinstance(st, bytes) else str(st)
    except (OSError, KeyError):
        return "damaged"


def _die_with_parent():
    """In the member's process: end (SIGTERM: a checkpoint) when the worker that started it dies."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def run_member(cli, directory, threads, checkpoint_every_ka):
    """One member, in the worker: skip it if its run completed, resume it from its checkpoint if it
    was stopped or killed, else start it. Returns a dict (member directory, status, wall_s, error)."""
    status = run_status(directory)
    if status == "completed":
        return {"directory": directory, "status": "skipped", "wall_s": 0.0, "error": ""}
    checkpoint = os.path.join(directory, "checkpoint.h5")
    if status and status != "damaged" and not status.startswith("failed") and os.path.exists(checkpoint):
        cmd = [cli, "resume", directory, "--quiet", "--threads", str(threads)]
    else:
        cmd = [cli, "run", os.path.join(directory, "scene.yaml"), "--out", directory, "--quiet", "--threads",
               str(threads), "--checkpoint-every", repr(float(checkpoint_every_ka)), "--overwrite"]
    start = time.monotonic()
    with open(os.path.join(directory, "log.txt"), "a") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, preexec_fn=_die_with_parent)
        try:
            rc = proc.wait()
        except BaseException:
            proc.terminate()
            proc.wait()
            raise
    wall = time.monotonic() - start
    if rc == 0:
        return {"directory": directory, "status": "completed", "wall_s": wall, "error": ""}
    with open(os.path.join(directory, "log.txt")) as log:
        tail = [line.rstrip() for line in log.readlines()[-5:]]
    what = "stopped" if rc == 130 else "failed"
    return {"directory": directory, "status": what, "wall_s": wall, "error": f"exit {rc}: " + " | ".join(tail)}


def _cluster(spec, workers):
    """A Dask client for the ensemble's cluster: an existing scheduler, a dask-jobqueue cluster, or
    an embedded LocalCluster of `workers` processes (default: cores / threads_per_member)."""
    from distributed import Client, LocalCluster

    c = spec.cluster
    if "scheduler" in c:
        return Client(c["scheduler"]), None
    if "jobqueue" in c:
        import dask_jobqueue

        jq = dict(c["jobqueue"])
        kind = jq.pop("kind", "slurm")
        jobs = int(jq.pop("jobs", 1))
        cls = {"slurm": dask_jobqueue.SLURMCluster, "pbs": dask_jobqueue.PBSCluster,
               "sge": dask_jobqueue.SGECluster, "lsf": dask_jobqueue.LSFCluster}.get(kind)
        if cls is None:
            raise EnsembleError(f"{spec.path}: cluster.jobqueue.kind must be slurm, pbs, sge or lsf")
        cluster = cls(**jq)
        cluster.scale(jobs=jobs)
        return Client(cluster), cluster
    n = workers or int(c.get("workers", 0)) or max(1, (os.cpu_count() or 1) // spec.threads_per_member)
    import logging

    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.WARNING)
    return Client(cluster), cluster


def run_ensemble(spec, cli, workers=0, progress=True, client=None):
    """Run every member not yet completed; returns {member name: result dict}. A member that
    fails is reported and the others go on. KeyboardInterrupt stops the ensemble (its members
    write checkpoints) and propagates."""
    from distributed import as_completed

    ms = members(spec)
    write_member_scenes(spec, ms)
    own = client is None
    cluster = None
    if own:
        client, cluster = _cluster(spec, workers)
    results = {}
    try:
        futures = {}
        for m in ms:
            f = client.submit(run_member, cli, m.directory, spec.threads_per_member, spec.checkpoint_every_ka,
                              key=f"sedem-{os.path.basename(spec.out)}-{m.name}", pure=False)
            futures[f] = m
        start = time.monotonic()
        done_wall = []
        for f in as_completed(futures):
            m = futures[f]
            try:
                r = f.result()
            except Exception as e:  # the worker died or the task raised
                r = {"directory": m.directory, "status": "failed", "wall_s": 0.0, "error": repr(e)}
            results[m.name] = r
            if r["status"] == "completed":
                done_wall.append(r["wall_s"])
            if progress:
                _progress(ms, results, done_wall, start, client)
                if r["status"] in ("failed", "stopped"):
                    print(f"\n{m.name}: {r['status']}: {r['error']}", file=sys.stderr)
    except KeyboardInterrupt:
        client.cancel(list(futures))
        raise
    finally:
        if own:
            client.close()
            if cluster is not None:
                cluster.close()
        if progress:
            print(file=sys.stderr)
    return results


def _progress(ms, results, done_wall, start, client):
    n = len(ms)
    done = sum(r["status"] in ("completed", "skipped") for r in results.values())
    failed = sum(r["status"] in ("failed", "stopped") for r in results.values())
    try:
        workers = max(1, len(client.scheduler_info()["workers"]))
    except Exception:
        workers = 1
    running = min(workers, n - len(results))
    left = n - len(results)
    eta = ""
    if done_wall:
        per = float(np.mean(done_wall))
        # the members still queued or running, spread over the workers
        secs = per * math.ceil(left / workers)
        eta = f"  ETA {int(secs // 3600):02d}:{int(secs % 3600 // 60):02d}:{int(secs % 60):02d}"
    el = time.monotonic() - start
    tty = sys.stderr.isatty()
    print(f"{chr(13) if tty else ''}ensemble: {done}/{n} done, {running} running, {failed} failed, elapsed {el:.0f} s{eta}   ",
          end="" if tty else "\n", file=sys.stderr, flush=True)


def _snapshot_rows(directory):
    """Rows of one member's run file: time and measures per snapshot, with the brink-trajectory
    class of each interval (sedem.classify_trajectory, tolerance one mean diameter)."""
    import h5py

    from . import TrajectoryClass, classify_trajectory

    rows = []
    brink = []
    radius_mean = float("nan")
    direction = 1
    with h5py.File(os.path.join(directory, "run.h5"), "r") as f:
        text = f["run/scene_text"][()]
        text = text.decode() if isinstance(text, bytes) else str(text)
        try:
            direction = int((_yaml().safe_load(text).get("supply") or {}).get("direction", 1))
        except Exception:
            direction = 1
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            r = {"time_ka": float(g.attrs["time_ka"]), "discs": int(g["id"].shape[0]),
                 "discs_lost": int(g.attrs.get("discs_lost", -1))}
            fr = g.get("front")
            for k in ("shoreline_x_m", "brink_x_m", "brink_z_m", "toe_x_m", "front_height_m", "foreset_dip_deg"):
                r[k] = float(fr.attrs[k]) if fr is not None else float("nan")
            fa = g.get("failure")
            r["failure_depth_m"] = float(fa.attrs["depth_m"]) if fa is not None else float("nan")
            r["failure_depth_fraction"] = float(fa.attrs["depth_fraction"]) if fa is not None else float("nan")
            if g["radius"].shape[0]:
                radius_mean = float(np.mean(g["radius"][()]))
            rows.append(r)
            brink.append((r["brink_x_m"], r["brink_z_m"]))
    classes = [""] * len(rows)
    ok = [k for k, b in enumerate(brink) if all(math.isfinite(v) for v in b)]
    if len(ok) >= 2 and math.isfinite(radius_mean):
        cls = classify_trajectory(np.array([brink[k] for k in ok]), direction, 2.0 * radius_mean)
        for k, c in zip(ok[1:], cls):
            classes[k] = TrajectoryClass(int(c)).name.lower()
    for r, c in zip(rows, classes):
        r["trajectory"] = c
    return rows


def gather(spec, results=None):
    """Write OUT/ensemble.csv, OUT/ensemble.h5 and OUT/summary.csv from the members' run files;
    returns the rows (dicts). Members without a completed run file are left out of the table
    (their status is in members.csv's companion, ensemble_status.csv)."""
    ms = members(spec)
    rows = []
    status_rows = []
    for m in ms:
        st = run_status(m.directory)
        r = (results or {}).get(m.name, {})
        status_rows.append([m.name, st or r.get("status") or "not run", r.get("wall_s", ""), r.get("error", "")])
        if st != "completed":
            continue
        for s in _snapshot_rows(m.directory):
            row = {"member": m.name, "point": m.point, "seed": m.seed}
            row.update({k: v for k, v in zip(spec.keys, m.values)})
            row.update(s)
            row["wall_s"] = r.get("wall_s", float("nan"))
            rows.append(row)
    columns = ["member", "point", "seed"] + spec.keys + ["time_ka"] + list(MEASURES) + ["trajectory", "wall_s"]
    with open(os.path.join(spec.out, "ensemble.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for row in rows:
            w.writerow(row)
    with open(os.path.join(spec.out, "ensemble_status.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["member", "status", "wall_s", "error"])
        w.writerows(status_rows)
    _write_h5(os.path.join(spec.out, "ensemble.h5"), columns, rows)
    _write_summary(spec, rows)
    return rows


def _write_h5(path, columns, rows):
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs["format"] = "sedem-ensemble"
        for c in columns:
            values = [row.get(c, "") for row in rows]
            if all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) for v in values) and values:
                f.create_dataset(c, data=np.array(values, dtype=np.float64))
            else:
                f.create_dataset(c, data=np.array([str(v) for v in values], dtype=h5py.string_dtype()))


def _write_summary(spec, rows):
    """Mean and standard deviation over the seeds of each sweep point and time."""
    groups = {}
    for row in rows:
        groups.setdefault((row["point"], row["time_ka"]), []).append(row)
    columns = ["point"] + spec.keys + ["time_ka", "seeds"]
    for m in MEASURES:
        columns += [m + "_mean", m + "_std"]
    with open(os.path.join(spec.out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for (p, t), rs in sorted(groups.items()):
            line = [p] + [rs[0][k] for k in spec.keys] + [t, len(rs)]
            for m in MEASURES:
                v = np.array([r[m] for r in rs], dtype=float)
                v = v[np.isfinite(v)]
                line += [float(np.mean(v)) if v.size else float("nan"), float(np.std(v)) if v.size else float("nan")]
            w.writerow(line)


def plot(spec, rows, measure, path):
    """A figure of `measure` against time, one line per sweep point (mean over the seeds) with
    the seeds' spread (min to max) shaded."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if measure not in MEASURES:
        raise EnsembleError(f"--plot: unknown measure '{measure}' (one of {', '.join(MEASURES)})")
    fig, ax = plt.subplots(figsize=(7, 4))
    for p, values in enumerate(spec.points):
        ts = sorted({r["time_ka"] for r in rows if r["point"] == p})
        if not ts:
            continue
        series = [np.array([r[measure] for r in rows if r["point"] == p and r["time_ka"] == t], dtype=float) for t in ts]
        mean = [np.nanmean(s) if np.isfinite(s).any() else np.nan for s in series]
        lo = [np.nanmin(s) if np.isfinite(s).any() else np.nan for s in series]
        hi = [np.nanmax(s) if np.isfinite(s).any() else np.nan for s in series]
        label = ", ".join(f"{k} = {v}" for k, v in zip(spec.keys, values)) or "all members"
        (line,) = ax.plot(ts, mean, marker="o", label=f"{label} ({len(spec.seeds)} seeds)")
        ax.fill_between(ts, lo, hi, color=line.get_color(), alpha=0.2)
    ax.set_xlabel("time (ka)")
    ax.set_ylabel(measure)
    ax.set_title(f"{os.path.basename(spec.path)}: mean over seeds, seed range shaded")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _find_cli(given):
    cli = given or os.environ.get("SEDEM_CLI") or shutil.which("sedem")
    if not cli or not os.path.exists(cli):
        raise EnsembleError("cannot find the sedem command: pass --sedem PATH or set SEDEM_CLI")
    return os.path.abspath(cli)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="sedem ensemble", description="Run an ensemble of scene runs on Dask "
                                 "(docs/ensembles.md): seeds x a sweep of scene keys, gathered into one table.")
    ap.add_argument("file", help="ensemble file (YAML)")
    ap.add_argument("--workers", type=int, default=0, help="LocalCluster workers (default: cores / threads_per_member)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (overrides the file's cluster)")
    ap.add_argument("--sedem", help="the sedem command (default: $SEDEM_CLI, then PATH)")
    ap.add_argument("--plot", metavar="MEASURE", help="also draw OUT/MEASURE.png (e.g. brink_x_m)")
    ap.add_argument("--gather-only", action="store_true", help="only gather the finished members' results")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    a = ap.parse_args(argv)
    try:
        spec = load_spec(a.file)
        if a.scheduler:
            spec.cluster = {"scheduler": a.scheduler}
        results = {}
        if not a.gather_only:
            results = run_ensemble(spec, _find_cli(a.sedem), workers=a.workers, progress=not a.quiet)
        rows = gather(spec, results)
        if a.plot:
            plot(spec, rows, a.plot, os.path.join(spec.out, a.plot + ".png"))
    except EnsembleError as e:
        print(f"sedem ensemble: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sedem ensemble: stopped (members checkpointed; run again to resume)", file=sys.stderr)
        return 130
    failed = {k: r for k, r in results.items() if r["status"] in ("failed", "stopped")}
    print(f"sedem ensemble: {len(results) - len(failed)} of {len(results)} members done, {len(failed)} failed; "
          f"{len(rows)} rows in {os.path.join(spec.out, 'ensemble.csv')}", file=sys.stderr)
    for k, r in sorted(failed.items()):
        print(f"  {k}: {r['error']}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
