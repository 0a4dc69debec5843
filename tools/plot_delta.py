"""Render the paper-like delta figure (Hardy 2018, Figures 2-6) from a sedem run file (HDF5).

One panel per output time, stacked top to bottom: discs drawn as true circles coloured by
deposition packet (alternating yellow/red bands like the paper's, or a cyclic palette), basement
segments as thick black lines, sea level in blue, a distance scale bar, equal aspect (no vertical
exaggeration) and a panel label "(a) 100 ka". The file layout is docs/output-format.md.

usage: plot_delta.py RUN.h5 OUT.png [--times 100 200 ...] [--packet-ka 40] [options]

Without --times every snapshot is drawn; with it, the snapshot nearest each requested time.
Without --packet-ka the packet numbers stored in the file are used; with it, packets are
recomputed from each disc's deposition time (packet = floor(deposition_time_ka / packet_ka)).

Brinks: by default every panel marks, with short vertical lines, the delta brink (topset
breakpoint) of each snapshot up to its time, from the `front` block the run wrote
(docs/analysis.md; `sedem analyse RUN.h5` adds it to older files) - the brink trajectory of the
paper's figures. Strain: when the snapshots carry a `strain` block (the scene's strain_tracking
effect), a panel of the incremental maximum shear strain is drawn under each snapshot panel, on one
fixed colour scale from 0 to STRAIN_MAX (0.05; --strain-max changes it), the same for every panel
and every figure, so panels of different runs compare; higher values saturate. Discs without a
value (deposited within the window, too few neighbours) are drawn pale grey. --no-strain leaves it
out.

Colour: --colour-by packet (default, the paper's) or a per-disc field the run recorded, drawn on one
continuous scale for all panels (2nd-98th percentile): deposition_time (ka), deposition_depth (m
below sea level at deposition), shoreline_distance (m from the shoreline at deposition),
cumulative_max_shear, cumulative_dilation (the scene's cumulative_strain effect). Discs without a
value are pale grey.

Bonds (the scene's bonds effect): the bonds that broke since the previous snapshot are marked on
each panel as small black crosses at the midpoint of their two discs (the fractures of the
interval; --no-fractures leaves them out), and the panel label counts them. Lithification: discs
that have lithified are drawn in their colour blended halfway to grey, and the panel label gives
the lithified fraction of the discs.

As a library: plot_delta(run_path, out_path, times=..., brinks=...) where `brinks` replaces the
file's brinks: "file" (default), None (no markers), a mapping {time_ka: [x, ...]} or a callable
taking the snapshot dict and returning [x, ...]; an entry may also be (x, z) to place the
marker's foot at z instead of at sea level.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Callable, Iterable, Mapping, Sequence, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.font_manager import FontProperties  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar  # noqa: E402

try:
    import h5py
except ImportError:  # pragma: no cover - reported by main()
    h5py = None

# The paper's alternating packet colours (yellow and red), and a cyclic palette of contrasting
# colours for when neighbouring packets should be told apart further back in time.
PAPER_PALETTE = ("#f3d23c", "#c9312b")
CYCLIC_PALETTE = ("#f3d23c", "#c9312b", "#3a78b5", "#5aa845", "#8e5aa8", "#e98b2a")
PRE_EXISTING_COLOUR = "#9a9a9a"  # packet < 0 (e.g. discs present before deposition began)
SEA_COLOUR = "#1f5fd6"

STRAIN_CMAP = "magma_r"
# Top of the incremental shear strain colour scale, the same for every panel and figure: avalanche
# and slump bands over the 1.5 ka window reach 0.05 and more, the settled pack stays below 0.005.
STRAIN_MAX = 0.05
NO_STRAIN_COLOUR = "#e4e4e4"
FRACTURE_COLOUR = "#111111"
LITHIFIED_GREY = np.array([0.45, 0.45, 0.45])

BrinkSpec = Union[
    None,
    str,
    Mapping[float, Iterable[Union[float, Sequence[float]]]],
    Callable[[dict], Iterable[Union[float, Sequence[float]]]],
]


class RunFileError(Exception):
    """The file is missing, not a sedem run file, or lacks what the figure needs."""


def _text(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


def _open(path: str):
    if h5py is None:
        raise RunFileError("h5py is not installed (it is in scripts/install-deps.sh's venv)")
    try:
        # No lock: a run that is still writing can be plotted (see docs/output-format.md).
        f = h5py.File(path, "r", locking=False)
    except OSError as e:
        raise RunFileError(f"{path}: cannot open as HDF5 ({e})") from e
    if _text(f.attrs.get("format", "")) != "sedem-run":
        f.close()
        raise RunFileError(f"{path}: not a sedem run file (root attribute format != 'sedem-run')")
    return f


def _metadata(f) -> dict:
    run = f["run"]
    meta = {k: _text(v) if isinstance(v, (bytes, str)) else (v.item() if hasattr(v, "item") else v)
            for k, v in run.attrs.items()}
    if "scene_text" in run:
        meta["scene_text"] = _text(run["scene_text"][()])
    return meta


def _snapshot_times(f) -> list[tuple[str, float]]:
    group = f.get("snapshots")
    if group is None:
        return []
    return [(name, float(group[name].attrs["time_ka"])) for name in sorted(group.keys())]


def _load_snapshot(f, name: str) -> dict:
    g = f["snapshots"][name]
    s = {k: float(g.attrs[k]) for k in ("time_ka", "model_time_s", "sea_level_m")}
    s["step"] = int(g.attrs["step"])
    s["name"] = name
    for k in ("id", "x", "z", "radius", "vx", "vz", "deposition_time_ka", "material", "package",
              "packet"):
        s[k] = g[k][()]
    b = g["boundary"]
    s["segments"] = np.asarray(b["segments"][()], dtype=float).reshape(-1, 4)
    s["segment_body"] = b["segment_body"][()]
    s["body_names"] = [_text(n) for n in b["body_names"][()]]
    if "front" in g:
        s["front"] = {k: (int(v) if k == "flags" else float(v)) for k, v in g["front"].attrs.items()}
    for k in ("deposition_depth_m", "deposition_shoreline_distance_m"):
        if k in g:
            s[k] = g[k][()]
    if "cumulative_strain" in g:
        s["cumulative_strain"] = {k: v[()] for k, v in g["cumulative_strain"].items()}
    if "lithified" in g:
        s["lithified"] = np.asarray(g["lithified"][()], dtype=bool)
    if "bonds" in g:
        bg = g["bonds"]
        s["bonds"] = {"count": int(bg["tension"].shape[0]),
                      "break_xz": np.asarray(bg["break_xz"][()], dtype=float).reshape(-1, 2),
                      "break_mode": bg["break_mode"][()]}
    if "strain" in g:
        st = g["strain"]
        s["strain"] = {k: st[k][()] for k in st.keys()}
        s["strain"]["window_ka"] = float(st.attrs["window_ka"])
    return s


BRINK_FLAG = 1 << 1  # front flags: brink found (sedem_front_flag)

# --colour-by choices: label and how to read the values from a snapshot dict (None: not recorded).
COLOUR_FIELDS = {
    "deposition_time": ("deposition time (ka)", lambda s: s.get("deposition_time_ka")),
    "deposition_depth": ("depth below sea level at deposition (m)", lambda s: s.get("deposition_depth_m")),
    "shoreline_distance": ("distance from the shoreline at deposition (m, seaward +)",
                           lambda s: s.get("deposition_shoreline_distance_m")),
    "cumulative_max_shear": ("cumulative maximum shear strain",
                             lambda s: s.get("cumulative_strain", {}).get("max_shear")),
    "cumulative_dilation": ("cumulative dilation",
                            lambda s: s.get("cumulative_strain", {}).get("dilation")),
}
FIELD_CMAP = "viridis"


def brink_trajectory(path: str) -> list[tuple[float, float, float]]:
    """(time_ka, brink x, brink z) of every snapshot whose front block has a brink, in time order."""
    f = _open(path)
    out = []
    with f:
        for name, t in _snapshot_times(f):
            g = f["snapshots"][name]
            if "front" in g and int(g["front"].attrs["flags"]) & BRINK_FLAG:
                out.append((t, float(g["front"].attrs["brink_x_m"]), float(g["front"].attrs["brink_z_m"])))
    return out


def read_run(path: str, times: Sequence[float] | None = None) -> tuple[dict, list[dict]]:
    """Metadata and snapshots (dicts of numpy arrays and scalars): every snapshot in file order,
    or only the one nearest each of `times` (in the order requested). Only those are loaded."""
    f = _open(path)
    try:
        with f:
            index = _snapshot_times(f)
            if not index:
                raise RunFileError(f"{path}: the run file has no snapshots")
            if times:
                have = np.array([t for _, t in index])
                names = [index[int(np.argmin(np.abs(have - t)))][0] for t in times]
            else:
                names = [n for n, _ in index]
            return _metadata(f), [_load_snapshot(f, n) for n in names]
    except KeyError as e:
        raise RunFileError(f"{path}: missing {e} (not the layout of docs/output-format.md)") from e


def packet_of(snap: dict, packet_ka: float | None) -> np.ndarray:
    """Packet number per disc: stored, or recomputed from deposition time."""
    if packet_ka is None:
        return np.asarray(snap["packet"], dtype=np.int64)
    if not packet_ka > 0:
        raise ValueError(f"packet_ka must be positive, got {packet_ka}")
    return np.floor(np.asarray(snap["deposition_time_ka"]) / packet_ka).astype(np.int64)


def packet_colours(packet: np.ndarray, palette: Sequence[str]) -> list[str]:
    return [PRE_EXISTING_COLOUR if p < 0 else palette[int(p) % len(palette)] for p in packet]


def _extent(snaps: list[dict]) -> tuple[float, float, float, float]:
    """Common x and z limits for all panels: deposits, sea level and the basement's x range."""
    xs, zs = [], []
    for s in snaps:
        if len(s["x"]):
            r = np.asarray(s["radius"])
            xs += [np.min(s["x"] - r), np.max(s["x"] + r)]
            zs += [np.min(s["z"] - r), np.max(s["z"] + r)]
        zs.append(s["sea_level_m"])
        if len(s["segments"]):
            seg = s["segments"]
            xs += [seg[:, [0, 2]].min(), seg[:, [0, 2]].max()]
    if not any(len(s["x"]) for s in snaps):
        # No deposits anywhere: frame the whole basement instead.
        for s in snaps:
            if len(s["segments"]):
                zs += [s["segments"][:, [1, 3]].min(), s["segments"][:, [1, 3]].max()]
    if not xs:
        xs = [0.0, 1.0]
    x0, x1, z0, z1 = min(xs), max(xs), min(zs), max(zs)
    dx = max(x1 - x0, 1.0)
    dz = max(z1 - z0, 1.0)
    pad_z = max(0.12 * dz, 0.01 * dx)
    return x0 - 0.01 * dx, x1 + 0.01 * dx, z0 - pad_z, z1 + pad_z


def _nice_length(span: float) -> float:
    """A round scale-bar length of about a fifth of the panel width."""
    target = span / 5.0
    p = 10.0 ** math.floor(math.log10(target))
    for m in (5.0, 2.0, 1.0):
        if m * p <= target:
            return m * p
    return p


def _brinks_for(brinks: BrinkSpec, snap: dict) -> list[tuple[float, float | None]]:
    if brinks is None:
        return []
    if isinstance(brinks, str):
        raise ValueError(f"brinks must be 'file', None, a mapping or a callable, got {brinks!r}")
    if callable(brinks):
        items = brinks(snap)
    else:
        items = None
        for t, v in brinks.items():
            if math.isclose(float(t), snap["time_ka"], rel_tol=0.0, abs_tol=1e-6):
                items = v
        items = items or []
    out = []
    for it in items:
        if isinstance(it, (tuple, list, np.ndarray)) and len(it) == 2:
            out.append((float(it[0]), float(it[1])))
        else:
            out.append((float(it), None))
    return out


def _field_colours(values: np.ndarray, norm) -> list:
    cmap = matplotlib.colormaps[FIELD_CMAP]
    return [cmap(norm(v)) if np.isfinite(v) else NO_STRAIN_COLOUR for v in values]


def plot_delta(run_path: str, out_path: str, times: Sequence[float] | None = None,
               packet_ka: float | None = None, brinks: BrinkSpec = "file",
               palette: Sequence[str] = PAPER_PALETTE, xlim: Sequence[float] | None = None,
               zlim: Sequence[float] | None = None, scale_m: float | None = None,
               width_in: float = 10.0, dpi: int = 150, title: str | None = None,
               strain: bool = True,
               strain_max: float | None = None, colour_by: str = "packet",
               fractures: bool = True) -> list[float]:
    """Draw the figure to out_path; returns the times (ka) of the panels drawn."""
    _, chosen = read_run(run_path, times)
    field_norm = None
    if colour_by != "packet":
        if colour_by not in COLOUR_FIELDS:
            raise ValueError(f"colour_by must be 'packet' or one of {', '.join(COLOUR_FIELDS)}, "
                             f"got {colour_by!r}")
        field_label, field_of = COLOUR_FIELDS[colour_by]
        missing = [s["time_ka"] for s in chosen if len(s["x"]) and field_of(s) is None]
        if missing:
            raise ValueError(f"the run file has no {colour_by} at "
                             + ", ".join(f"{t:g}" for t in missing) + " ka"
                             + (" (the scene needs the cumulative_strain effect)"
                                if colour_by.startswith("cumulative") else ""))
        vals = [np.asarray(field_of(s), dtype=float) for s in chosen if len(s["x"])]
        vals = np.concatenate(vals) if vals else np.zeros(0)
        vals = vals[np.isfinite(vals)]
        lo, hi = (np.percentile(vals, [2, 98]) if vals.size else (0.0, 1.0))
        field_norm = matplotlib.colors.Normalize(vmin=float(lo), vmax=float(hi if hi > lo else lo + 1))
    if isinstance(brinks, str):
        if brinks != "file":
            raise ValueError(f"brinks must be 'file', None, a mapping or a callable, got {brinks!r}")
        trajectory = brink_trajectory(run_path)
        brinks = lambda snap: [(x, z) for t, x, z in trajectory if t <= snap["time_ka"] + 1e-9]  # noqa: E731
    strained = strain and any("strain" in s for s in chosen)
    if strain_max is None:
        strain_max = STRAIN_MAX
    if not strain_max > 0:
        raise ValueError(f"strain_max must be > 0, got {strain_max!r}")
    x0, x1, z0, z1 = _extent(chosen)
    if xlim:
        x0, x1 = xlim
    if zlim:
        z0, z1 = zlim
    if not (x1 > x0 and z1 > z0):
        raise ValueError(f"empty plot limits x=[{x0}, {x1}] z=[{z0}, {z1}]")
    n = len(chosen)
    rows = 2 * n if strained else n
    panel_h = max(width_in * (z1 - z0) / (x1 - x0), 0.35)
    fig_h = rows * panel_h + 0.25 * (rows + 1) + (0.35 if title else 0.0) + (0.9 if strained else 0.0)
    fig, axes = plt.subplots(rows, 1, figsize=(width_in + 0.4, fig_h), squeeze=False)
    axes = axes[:, 0]
    strain_axes = axes[1::2] if strained else []
    axes = axes[0::2] if strained else axes
    bar = scale_m or _nice_length(x1 - x0)
    marker_h = 0.08 * (z1 - z0)
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=strain_max) if strained else None
    for k, (sax, s) in enumerate(zip(strain_axes, chosen)):
        if "strain" in s and len(s["x"]):
            gam = np.asarray(s["strain"]["max_shear"], dtype=float)
            cmap = matplotlib.colormaps[STRAIN_CMAP]
            colours = [cmap(norm(g)) if np.isfinite(g) else NO_STRAIN_COLOUR for g in gam]
            sax.add_collection(PatchCollection(
                [Circle((a, b), r) for a, b, r in zip(s["x"], s["z"], s["radius"])],
                facecolors=colours, edgecolors="none", linewidths=0.0))
            label = (f"incremental max shear strain, {s['time_ka'] - s['strain']['window_ka']:g}"
                     f"-{s['time_ka']:g} ka")
        else:
            label = f"no strain at {s['time_ka']:g} ka (earlier than one window into the run)"
        if len(s["segments"]):
            sax.add_collection(LineCollection(s["segments"].reshape(-1, 2, 2), colors="black",
                                              linewidths=2.5, capstyle="round", zorder=4))
        sax.axhline(s["sea_level_m"], color=SEA_COLOUR, linewidth=0.8, zorder=3)
        sax.set_xlim(x0, x1)
        sax.set_ylim(z0, z1)
        sax.set_aspect("equal", adjustable="box")
        sax.set_xticks([])
        sax.set_yticks([])
        sax.text(0.005, 0.96, label, transform=sax.transAxes, ha="left", va="top", fontsize=8,
                 zorder=6, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
    for k, (ax, s) in enumerate(zip(axes, chosen)):
        if len(s["x"]):
            faces = (packet_colours(packet_of(s, packet_ka), palette) if field_norm is None
                     else _field_colours(np.asarray(field_of(s), dtype=float), field_norm))
            if "lithified" in s:
                faces = [tuple(0.5 * np.asarray(matplotlib.colors.to_rgb(c)) + 0.5 * LITHIFIED_GREY) if lith else c
                         for c, lith in zip(faces, s["lithified"])]
            discs = PatchCollection(
                [Circle((a, b), r) for a, b, r in zip(s["x"], s["z"], s["radius"])],
                facecolors=faces, edgecolors="none", linewidths=0.0)
            ax.add_collection(discs)
        notes = []
        if "lithified" in s and len(s["x"]):
            notes.append(f"{100.0 * np.mean(s['lithified']):.0f}% lithified")
        if "bonds" in s:
            br = s["bonds"]["break_xz"]
            notes.append(f"{s['bonds']['count']} bonds, {len(br)} broken since the last panel")
            if fractures and len(br):
                ax.scatter(br[:, 0], br[:, 1], marker="x", s=6, linewidths=0.6, color=FRACTURE_COLOUR, zorder=5)
        ax.axhline(s["sea_level_m"], color=SEA_COLOUR, linewidth=1.2, zorder=3)
        if len(s["segments"]):
            seg = s["segments"]
            ax.add_collection(LineCollection(seg.reshape(-1, 2, 2), colors="black",
                                             linewidths=2.5, capstyle="round", zorder=4))
        for bx, bz in _brinks_for(brinks, s):
            foot = s["sea_level_m"] if bz is None else bz
            ax.plot([bx, bx], [foot, foot + marker_h], color="black", linewidth=1.5, zorder=5)
        ax.set_xlim(x0, x1)
        ax.set_ylim(z0, z1)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ax.spines.values():
            side.set_linewidth(0.6)
        ax.text(0.005, 0.96, f"({chr(ord('a') + k) if k < 26 else k + 1}) {s['time_ka']:g} ka"
                + "".join(f"; {t}" for t in notes),
                transform=ax.transAxes, ha="left", va="top", fontsize=9, zorder=6,
                bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
        if k == n - 1:
            if strained:
                ax = strain_axes[-1]
            label = f"{bar / 1000:g} km" if bar >= 1000 else f"{bar:g} m"
            # Below the bottom panel's right corner, clear of the deposits and the basement.
            ax.add_artist(AnchoredSizeBar(ax.transData, bar, label, loc="upper right", pad=0.1,
                                          borderpad=0.0, sep=2, frameon=False, size_vertical=0,
                                          fontproperties=FontProperties(size=8),
                                          bbox_to_anchor=(1.0, -0.02),
                                          bbox_transform=ax.transAxes))
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout(h_pad=0.4)
    bars = []
    if strained:
        bars.append((norm, STRAIN_CMAP, f"incremental maximum shear strain (fixed scale 0 to {strain_max:g})", "max"))
    if field_norm is not None:
        bars.append((field_norm, FIELD_CMAP, field_label, "both"))
    if bars:
        # Room under the scale bar for the colour bars with their ticks and labels.
        fig.subplots_adjust(bottom=0.9 / fig_h)
        for k, (bnorm, cmap, label, extend) in enumerate(bars):
            left = 0.35 if len(bars) == 1 else 0.12 + 0.46 * k
            cax = fig.add_axes([left, 0.42 / fig_h, 0.3, 0.1 / fig_h])
            cb = fig.colorbar(matplotlib.cm.ScalarMappable(norm=bnorm, cmap=cmap), cax=cax,
                              orientation="horizontal", extend=extend)
            cb.set_label(label, fontsize=8)
            cb.ax.tick_params(labelsize=7)
    fig.savefig(out_path, dpi=dpi)
    plt.close(fig)
    return [s["time_ka"] for s in chosen]


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="run file (HDF5) written by sedem")
    p.add_argument("out", help="figure to write (PNG, or any format matplotlib knows)")
    p.add_argument("--times", type=float, nargs="+", metavar="KA",
                   help="draw the snapshots nearest these times (ka); default: all")
    p.add_argument("--packet-ka", type=float, metavar="KA",
                   help="recompute packets from deposition time with this length (paper: 40)")
    p.add_argument("--palette", choices=("paper", "cyclic"), default="paper",
                   help="paper: alternating yellow/red; cyclic: six contrasting colours")
    p.add_argument("--xlim", type=float, nargs=2, metavar=("X0", "X1"), help="x range (m)")
    p.add_argument("--zlim", type=float, nargs=2, metavar=("Z0", "Z1"), help="z range (m)")
    p.add_argument("--scale-m", type=float, help="scale bar length (m); default: a round fifth of the width")
    p.add_argument("--width", type=float, default=10.0, help="panel width (inches)")
    p.add_argument("--dpi", type=int, default=150)
    p.add_argument("--title")
    p.add_argument("--no-brinks", action="store_true", help="no brink markers")
    p.add_argument("--no-strain", action="store_true", help="no strain panels")
    p.add_argument("--no-fractures", action="store_true", help="no marks at the bonds broken since the last panel")
    p.add_argument("--strain-max", type=float, default=STRAIN_MAX,
                   help=f"top of the fixed strain colour scale (default {STRAIN_MAX:g})")
    p.add_argument("--colour-by", choices=("packet",) + tuple(COLOUR_FIELDS), default="packet",
                   help="disc colour: deposition packet (the paper's) or a recorded field")
    a = p.parse_args(argv)
    palette = PAPER_PALETTE if a.palette == "paper" else CYCLIC_PALETTE
    try:
        drawn = plot_delta(a.run, a.out, times=a.times, packet_ka=a.packet_ka, palette=palette,
                           xlim=a.xlim, zlim=a.zlim, scale_m=a.scale_m, width_in=a.width,
                           dpi=a.dpi, title=a.title, brinks=None if a.no_brinks else "file",
                           strain=not a.no_strain, strain_max=a.strain_max,
                           colour_by=a.colour_by, fractures=not a.no_fractures)
    except (RunFileError, ValueError, KeyError) as e:
        print(f"plot_delta.py: error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {a.out}: {len(drawn)} panels at " + ", ".join(f"{t:g}" for t in drawn) + " ka")
    return 0


if __name__ == "__main__":
    sys.exit(main())
