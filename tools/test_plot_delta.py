"""pytest: tools/plot_delta.py draws the figure from a run file in the layout of
docs/output-format.md (built here with h5py, so this runs without the C++ build)."""
import os
import sys

import numpy as np
import pytest

h5py = pytest.importorskip("h5py")
pytest.importorskip("matplotlib")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_delta  # noqa: E402

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def write_run(path, times=(100.0, 200.0, 300.0), discs=40, fmt="sedem-run"):
    """A small run file in sedem's layout: a wedge of discs over a faulted basement."""
    rng = np.random.default_rng(1)
    text = h5py.string_dtype()
    with h5py.File(path, "w") as f:
        f.attrs["format"] = fmt
        f.attrs["format_version"] = np.int32(1)
        run = f.create_group("run")
        for k, v in dict(library_version="0.1.0", start_time_utc="2025-01-01T00:00:00Z",
                         scene_path="scene.yaml").items():
            run.attrs[k] = v
        run.attrs["seed"] = np.uint64(3)
        for k, v in dict(model_seconds_per_ka=79.49, packet_ka=40.0, duration_ka=500.0).items():
            run.attrs[k] = v
        run.create_dataset("scene_text", data="name: test\n", dtype=text).attrs["units"] = "1"
        f.create_group("snapshots")
        for k, t in enumerate(times):
            n = discs * (k + 1)
            g = f.create_group(f"snapshots/{k:06d}")
            g.attrs["time_ka"] = t
            g.attrs["model_time_s"] = t * 79.49
            g.attrs["sea_level_m"] = 0.4 * t
            g.attrs["step"] = np.uint64(1000 * (k + 1))
            x = rng.uniform(0.0, 400.0 * (k + 1), n)
            dep = np.sort(rng.uniform(0.0, t, n))
            data = dict(id=(np.arange(n, dtype=np.uint64), "1"), x=(x, "m"),
                        z=(-80.0 + rng.uniform(0.0, 60.0, n), "m"),
                        radius=(rng.uniform(6.25, 15.625, n), "m"), vx=(np.zeros(n), "m/s"),
                        vz=(np.zeros(n), "m/s"), deposition_time_ka=(dep, "ka"),
                        material=(np.zeros(n, np.int32), "1"),
                        package=(dep.astype(np.int32), "1"),
                        packet=((dep // 40).astype(np.int32), "1"))
            for name, (arr, units) in data.items():
                g.create_dataset(name, data=arr).attrs["units"] = units
            b = g.create_group("boundary")
            b.create_dataset("segments", data=np.array([[-100.0, -80.0, 300.0, -80.0],
                                                        [300.0, -80.0, 300.0 + 0.5 * t, -80.0 - 0.866 * t],
                                                        [300.0 + 0.5 * t, -80.0 - 0.866 * t, 2000.0, -80.0 - 0.866 * t]])
                             ).attrs["units"] = "m"
            b.create_dataset("segment_body", data=np.array([0, 1, 1], np.int32)).attrs["units"] = "1"
            b.create_dataset("body_names", data=["footwall", "hanging_wall"], dtype=text).attrs["units"] = "1"
    return path


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG_MAGIC


def test_cli_writes_png(tmp_path, capsys):
    run = write_run(str(tmp_path / "run.h5"))
    out = tmp_path / "fig.png"
    assert plot_delta.main([run, str(out), "--times", "100", "300", "--packet-ka", "40"]) == 0
    assert out.stat().st_size > 1000 and is_png(out)
    assert "2 panels at 100, 300 ka" in capsys.readouterr().out


def test_every_snapshot_by_default_and_nearest_time(tmp_path):
    run = write_run(str(tmp_path / "run.h5"))
    assert plot_delta.plot_delta(run, str(tmp_path / "all.png")) == [100.0, 200.0, 300.0]
    assert plot_delta.plot_delta(run, str(tmp_path / "near.png"), times=[190, 1000]) == [200.0, 300.0]


def test_packets_stored_or_recomputed():
    snap = {"packet": np.array([0, 1, -1]), "deposition_time_ka": np.array([5.0, 45.0, 130.0])}
    assert plot_delta.packet_of(snap, None).tolist() == [0, 1, -1]
    assert plot_delta.packet_of(snap, 40.0).tolist() == [0, 1, 3]
    colours = plot_delta.packet_colours(np.array([0, 1, 2, -1]), plot_delta.PAPER_PALETTE)
    assert colours == [plot_delta.PAPER_PALETTE[0], plot_delta.PAPER_PALETTE[1],
                       plot_delta.PAPER_PALETTE[0], plot_delta.PRE_EXISTING_COLOUR]
    with pytest.raises(ValueError):
        plot_delta.packet_of(snap, 0.0)


def test_brink_hook_mapping_and_callable(tmp_path):
    run = write_run(str(tmp_path / "run.h5"))
    seen = []

    def brinks(snap):
        seen.append(snap["time_ka"])
        return [snap["x"].max(), (100.0, -20.0)]

    plot_delta.plot_delta(run, str(tmp_path / "b1.png"), brinks=brinks)
    assert seen == [100.0, 200.0, 300.0]
    out = tmp_path / "b2.png"
    plot_delta.plot_delta(run, str(out), times=[100, 200], brinks={100.0: [150.0], 200.0: [260.0, 300.0]},
                          palette=plot_delta.CYCLIC_PALETTE, scale_m=250.0)
    assert is_png(out)


def test_errors_name_the_file(tmp_path, capsys):
    missing = str(tmp_path / "missing.h5")
    assert plot_delta.main([missing, str(tmp_path / "x.png")]) == 1
    assert "missing.h5" in capsys.readouterr().err
    other = write_run(str(tmp_path / "other.h5"), fmt="something-else")
    with pytest.raises(plot_delta.RunFileError, match="not a sedem run file"):
        plot_delta.read_run(other)
    empty = write_run(str(tmp_path / "empty.h5"), times=())
    with pytest.raises(plot_delta.RunFileError, match="no snapshots"):
        plot_delta.read_run(empty)


def test_run_file_from_env(tmp_path):
    """SEDEM_RUN_H5 (set by ctest to a file the C++ writer made) plots too."""
    path = os.environ.get("SEDEM_RUN_H5")
    if not path:
        pytest.skip("SEDEM_RUN_H5 not set (ctest sets it to a file written by lib/io)")
    meta, snaps = plot_delta.read_run(path)
    assert meta["library_version"] and snaps
    out = tmp_path / "cpp.png"
    plot_delta.plot_delta(path, str(out), brinks=lambda s: [float(np.median(s["x"]))] if len(s["x"]) else [])
    assert is_png(out)


def add_analysis(path, brinks=((100.0, 150.0, -10.0), (200.0, 260.0, 0.0), (300.0, 300.0, 30.0)),
                 strain_from=1):
    """Front blocks with the given brinks, and strain blocks from snapshot `strain_from` on."""
    with h5py.File(path, "a") as f:
        for k, name in enumerate(sorted(f["snapshots"].keys())):
            g = f["snapshots"][name]
            fr = g.create_group("front")
            fr.attrs["flags"] = np.int32(plot_delta.BRINK_FLAG)
            fr.attrs["brink_x_m"] = brinks[k][1]
            fr.attrs["brink_z_m"] = brinks[k][2]
            if k >= strain_from:
                n = len(g["x"])
                st = g.create_group("strain")
                st.attrs["window_ka"] = 1.5
                gam = np.linspace(0.0, 0.2, n)
                gam[0] = np.nan
                st.create_dataset("max_shear", data=gam)
                st.create_dataset("neighbours", data=np.full(n, 6, np.int32))
    return path


def test_brinks_and_strain_from_the_file(tmp_path, monkeypatch):
    run = add_analysis(write_run(str(tmp_path / "run.h5")))
    assert plot_delta.brink_trajectory(run) == [(100.0, 150.0, -10.0), (200.0, 260.0, 0.0), (300.0, 300.0, 30.0)]
    marked, strain_panels = [], []
    real_plot = plot_delta.plt.Axes.plot

    def spy_plot(ax, xs, zs, *a, **k):
        marked.append((xs[0], zs[0]))
        return real_plot(ax, xs, zs, *a, **k)

    monkeypatch.setattr(plot_delta.plt.Axes, "plot", spy_plot)
    real_text = plot_delta.plt.Axes.text

    def spy_text(ax, x, y, s, *a, **k):
        if "shear strain" in s or "no strain" in s:
            strain_panels.append(s)
        return real_text(ax, x, y, s, *a, **k)

    monkeypatch.setattr(plot_delta.plt.Axes, "text", spy_text)
    out = tmp_path / "fig.png"
    plot_delta.plot_delta(run, str(out))
    assert is_png(out)
    # Each panel marks the brinks up to its time: 1 + 2 + 3 markers, at the brinks' (x, z).
    assert marked == [(150.0, -10.0), (150.0, -10.0), (260.0, 0.0), (150.0, -10.0), (260.0, 0.0), (300.0, 30.0)]
    # A strain panel under every snapshot panel; the first has no strain block.
    assert strain_panels == ["no strain at 100 ka (earlier than one window into the run)",
                             "incremental max shear strain, 198.5-200 ka",
                             "incremental max shear strain, 298.5-300 ka"]
    marked.clear()
    strain_panels.clear()
    plot_delta.plot_delta(run, str(out), brinks=None, strain=False)
    assert marked == [] and strain_panels == []


def test_strain_panels_make_the_figure_taller(tmp_path):
    plain = write_run(str(tmp_path / "plain.h5"))
    strained = add_analysis(write_run(str(tmp_path / "strained.h5")))
    import matplotlib.image as mpimg
    plot_delta.plot_delta(plain, str(tmp_path / "a.png"), dpi=50)
    plot_delta.plot_delta(strained, str(tmp_path / "b.png"), dpi=50)
    ha = mpimg.imread(str(tmp_path / "a.png")).shape[0]
    hb = mpimg.imread(str(tmp_path / "b.png")).shape[0]
    assert hb > 1.8 * ha


def test_colour_by_a_recorded_field(tmp_path, monkeypatch):
    run = write_run(str(tmp_path / "run.h5"))
    # Without the field in the file: an error naming it, and the effect for cumulative strain.
    with pytest.raises(ValueError, match="no cumulative_max_shear.*cumulative_strain effect"):
        plot_delta.plot_delta(run, str(tmp_path / "x.png"), colour_by="cumulative_max_shear")
    with pytest.raises(ValueError, match="colour_by must be"):
        plot_delta.plot_delta(run, str(tmp_path / "x.png"), colour_by="porosity")
    with h5py.File(run, "a") as f:
        for name in f["snapshots"]:
            g = f["snapshots"][name]
            n = len(g["x"])
            cs = g.create_group("cumulative_strain")
            gam = np.linspace(0.0, 1.0, n)
            gam[0] = np.nan
            cs.create_dataset("max_shear", data=gam)
    # Discs coloured on one viridis scale over all panels, NaN pale grey.
    faces = []
    real_init = plot_delta.PatchCollection.__init__

    def spy_init(self, patches, *a, facecolors=None, **k):
        faces.append(list(facecolors))
        return real_init(self, patches, *a, facecolors=facecolors, **k)

    monkeypatch.setattr(plot_delta.PatchCollection, "__init__", spy_init)
    out = tmp_path / "fig.png"
    plot_delta.plot_delta(run, str(out), colour_by="cumulative_max_shear", strain=False)
    assert is_png(out)
    assert len(faces) == 3
    cmap = plot_delta.matplotlib.colormaps["viridis"]
    last = faces[-1]
    assert last[0] == plot_delta.NO_STRAIN_COLOUR
    assert np.allclose(last[-1], cmap(1.0))  # the largest value is above the 98th percentile
    assert plot_delta.main([run, str(tmp_path / "cli.png"), "--colour-by", "deposition_time"]) == 0


def test_strain_colour_scale_is_fixed(tmp_path, monkeypatch):
    """Strain panels of different runs share one scale: 0 to STRAIN_MAX, whatever the values."""
    faces = []
    real_init = plot_delta.PatchCollection.__init__

    def spy_init(self, patches, *a, facecolors=None, **k):
        faces.append(list(facecolors))
        return real_init(self, patches, *a, facecolors=facecolors, **k)

    monkeypatch.setattr(plot_delta.PatchCollection, "__init__", spy_init)
    cmap = plot_delta.matplotlib.colormaps[plot_delta.STRAIN_CMAP]
    for top in (0.2, 0.004):  # a run with strong strain and one with almost none
        run = add_analysis(write_run(str(tmp_path / f"run{top}.h5")))
        with h5py.File(run, "a") as f:
            for name in f["snapshots"]:
                g = f["snapshots"][name]
                if "strain" in g:
                    gam = np.linspace(0.0, top, len(g["x"]))
                    gam[0], gam[1], gam[2] = np.nan, 0.0, 0.5 * plot_delta.STRAIN_MAX
                    del g["strain/max_shear"]
                    g["strain"].create_dataset("max_shear", data=gam)
        faces.clear()
        plot_delta.plot_delta(run, str(tmp_path / f"fig{top}.png"))
        strain_faces = [fc for fc in faces if fc[0] == plot_delta.NO_STRAIN_COLOUR]
        assert len(strain_faces) == 2
        for fc in strain_faces:
            assert np.allclose(fc[1], cmap(0.0))
            assert np.allclose(fc[2], cmap(0.5))
    with pytest.raises(ValueError, match="strain_max must be > 0"):
        plot_delta.plot_delta(run, str(tmp_path / "x.png"), strain_max=0.0)


def test_fractures_and_lithified_discs(tmp_path, monkeypatch):
    """Bond breaks since the last snapshot are marked as crosses and counted, lithified discs are
    drawn greyed and their fraction given (docs/output-format.md, bonds and lithified)."""
    run = write_run(str(tmp_path / "run.h5"), times=(100.0, 200.0), discs=10)
    with h5py.File(run, "a") as f:
        for k, name in enumerate(sorted(f["snapshots"])):
            g = f["snapshots"][name]
            n = len(g["x"])
            lith = np.zeros(n, np.int32)
            lith[: n // 2] = 1
            g.create_dataset("lithified", data=lith)
            b = g.create_group("bonds")
            b.create_dataset("pairs", data=np.array([[0, 1], [1, 2]], np.uint64))
            b.create_dataset("tension", data=np.zeros(2))
            b.create_dataset("shear_force", data=np.zeros(2))
            nb = 3 * k  # none before the first panel, three before the second
            b.create_dataset("break_pairs", data=np.zeros((nb, 2), np.uint64))
            b.create_dataset("break_time_s", data=np.zeros(nb))
            b.create_dataset("break_xz", data=np.array([[50.0 * (j + 1), -40.0] for j in range(nb)]).reshape(nb, 2))
            b.create_dataset("break_force", data=np.ones(nb))
            b.create_dataset("break_mode", data=np.ones(nb, np.int32))
            b.create_dataset("totals", data=np.array([nb, 0], np.uint64))
    crosses, labels, faces = [], [], []
    real_scatter, real_text = plot_delta.plt.Axes.scatter, plot_delta.plt.Axes.text
    real_init = plot_delta.PatchCollection.__init__

    def spy_scatter(ax, xs, zs, *a, **k):
        crosses.append(list(zip(xs, zs)))
        return real_scatter(ax, xs, zs, *a, **k)

    def spy_text(ax, x, y, s, *a, **k):
        labels.append(s)
        return real_text(ax, x, y, s, *a, **k)

    def spy_init(self, patches, *a, facecolors=None, **k):
        faces.append(list(facecolors))
        return real_init(self, patches, *a, facecolors=facecolors, **k)

    monkeypatch.setattr(plot_delta.plt.Axes, "scatter", spy_scatter)
    monkeypatch.setattr(plot_delta.plt.Axes, "text", spy_text)
    monkeypatch.setattr(plot_delta.PatchCollection, "__init__", spy_init)
    out = tmp_path / "fig.png"
    plot_delta.plot_delta(run, str(out), palette=("#ff0000",))
    assert is_png(out)
    assert crosses == [[(50.0, -40.0), (100.0, -40.0), (150.0, -40.0)]]
    assert "(a) 100 ka; 50% lithified; 2 bonds, 0 broken since the last panel" in labels
    assert "(b) 200 ka; 50% lithified; 2 bonds, 3 broken since the last panel" in labels
    # Lithified discs: red blended halfway to grey; the others red.
    first = faces[0]
    assert np.allclose(first[0], (0.725, 0.225, 0.225)) and first[-1] == "#ff0000"
    crosses.clear()
    plot_delta.plot_delta(run, str(out), fractures=False)
    assert crosses == []
