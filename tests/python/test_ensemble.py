"""sedem.ensemble on a real Dask LocalCluster (2 workers): a 2-seed x 3-value sweep of the demo
shortened to 150 ka, one value invalid so that its members fail and are reported while the rest
finish; a re-run skips the finished members; a member re-run alone gives its run bit for bit."""
import csv
import os
import subprocess

import numpy as np
import pytest

pytest.importorskip("distributed")
h5py = pytest.importorskip("h5py")
pytest.importorskip("yaml")

from sedem import ensemble  # noqa: E402

CLI = os.environ.get("SEDEM_CLI", "")
SOURCE = os.environ.get("SEDEM_SOURCE_DIR", "")


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    if not (CLI and os.path.exists(CLI) and SOURCE):
        pytest.skip("SEDEM_CLI and SEDEM_SOURCE_DIR name the sedem command and the source tree")
    d = tmp_path_factory.mktemp("ensemble")
    demo = open(os.path.join(SOURCE, "examples", "scenes", "demo.yaml")).read()
    demo = demo.replace("duration_ka: 500", "duration_ka: 150").replace(
        "output_ka: [100, 200, 300, 400, 500]", "output_ka: [100, 150]")
    (d / "scene.yaml").write_text(demo)
    (d / "ensemble.yaml").write_text(
        "scene: scene.yaml\n"
        "out: out\n"
        "seeds: [1, 2]\n"
        "sweep:\n"
        "  mode: cross\n"
        "  keys:\n"
        "    supply.area_m2_per_ka: [5000, 8000, -1]\n"
        "threads_per_member: 1\n"
        "checkpoint_every_ka: 25\n")
    return d


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_sweep_runs_reports_failures_and_gathers(setup):
    spec = ensemble.load_spec(setup / "ensemble.yaml")
    assert [m.name for m in ensemble.members(spec)] == [
        "p000-seed1", "p000-seed2", "p001-seed1", "p001-seed2", "p002-seed1", "p002-seed2"]
    results = ensemble.run_ensemble(spec, CLI, workers=2, progress=False)
    status = {k: r["status"] for k, r in results.items()}
    assert status == {"p000-seed1": "completed", "p000-seed2": "completed", "p001-seed1": "completed",
                      "p001-seed2": "completed", "p002-seed1": "failed", "p002-seed2": "failed"}
    assert "area_m2_per_ka" in results["p002-seed1"]["error"]  # the library's message reaches the report
    rows = ensemble.gather(spec, results)
    assert len(rows) == 4 * 2  # four finished members, snapshots at 100 and 150 ka
    table = rows_of(setup / "out" / "ensemble.csv")
    assert len(table) == 8
    assert {r["supply.area_m2_per_ka"] for r in table} == {"5000", "8000"}
    for r in table:
        assert float(r["discs"]) > 0 and float(r["discs_lost"]) >= 0
    assert sum(np.isfinite(float(r["brink_x_m"])) for r in table) >= 6  # a front in most snapshots
    assert {r["time_ka"] for r in table} == {"100.0", "150.0"}
    # More supply, more discs: the sweep reached the scenes.
    discs = {(r["supply.area_m2_per_ka"], r["seed"]): float(r["discs"]) for r in table if r["time_ka"] == "150.0"}
    assert discs[("8000", "1")] > discs[("5000", "1")]
    summary = rows_of(setup / "out" / "summary.csv")
    assert len(summary) == 2 * 2 and all(r["seeds"] == "2" for r in summary)
    with h5py.File(setup / "out" / "ensemble.h5", "r") as f:
        assert f["brink_x_m"].shape == (8,)
    st = {r["member"]: r for r in rows_of(setup / "out" / "ensemble_status.csv")}
    assert sum(r["status"] == "completed" for r in st.values()) == 4
    assert st["p002-seed2"]["status"] == "failed" and "area_m2_per_ka" in st["p002-seed2"]["error"]
    ensemble.plot(spec, rows, "brink_x_m", str(setup / "out" / "brink.png"))
    assert (setup / "out" / "brink.png").stat().st_size > 1000


def test_rerun_skips_finished_members(setup):
    spec = ensemble.load_spec(setup / "ensemble.yaml")
    results = ensemble.run_ensemble(spec, CLI, workers=2, progress=False)
    assert {k: r["status"] for k, r in results.items() if r["status"] == "skipped"}.keys() == {
        "p000-seed1", "p000-seed2", "p001-seed1", "p001-seed2"}
    assert results["p002-seed1"]["status"] == "failed"


def test_member_reruns_alone_bit_for_bit(setup, tmp_path):
    member = setup / "out" / "p001-seed2"
    subprocess.run([CLI, "run", str(member / "scene.yaml"), "--out", str(tmp_path / "alone"), "--quiet"],
                   check=True, capture_output=True)
    with h5py.File(member / "run.h5", "r") as a, h5py.File(tmp_path / "alone" / "run.h5", "r") as b:
        for name in a["snapshots"]:
            assert np.array_equal(a["snapshots"][name]["x"][()], b["snapshots"][name]["x"][()])
            assert np.array_equal(a["snapshots"][name]["z"][()], b["snapshots"][name]["z"][()])


def test_bad_ensemble_files(tmp_path):
    (tmp_path / "s.yaml").write_text("seed: 1\nsupply: {area_m2_per_ka: 1}\n")
    for text, message in [
        ("scene: s.yaml\nout: o\nseeds: []\n", "seeds"),
        ("scene: missing.yaml\nout: o\n", "is not a file"),
        ("scene: s.yaml\nout: o\nsweep: {keys: {supply.nope: [1]}}\n", "not a key of the scene"),
        ("scene: s.yaml\nout: o\nsweep: {mode: zip, keys: {supply.area_m2_per_ka: [1, 2], seed: [1]}}\n", "one length"),
        ("scene: s.yaml\nout: o\ncolour: red\n", "unknown key"),
    ]:
        (tmp_path / "e.yaml").write_text(text)
        with pytest.raises(ensemble.EnsembleError, match=message):
            ensemble.load_spec(tmp_path / "e.yaml")
