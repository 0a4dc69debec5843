"""Plot a disc snapshot CSV (id,x_m,y_m,radius_m,...) as filled discs coloured by id, to PNG.

usage: plot_pile.py snapshot.csv figure.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def main(src: str, dst: str) -> None:
    data = np.loadtxt(src, delimiter=",", skiprows=1, ndmin=2)
    ids, x, y, r = data[:, 0], data[:, 1], data[:, 2], data[:, 3]
    fig, ax = plt.subplots(figsize=(5, 8))
    discs = PatchCollection([Circle((a, b), c) for a, b, c in zip(x, y, r)], cmap="viridis")
    discs.set_array(ids)
    ax.add_collection(discs)
    ax.set_xlim(x.min() - r.max() - 5, x.max() + r.max() + 5)
    ax.set_ylim(min(0.0, y.min() - r.max()) - 5, y.max() + r.max() + 5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{len(x)} settled discs (colour: id = order of addition)")
    fig.colorbar(discs, ax=ax, label="disc id")
    fig.tight_layout()
    fig.savefig(dst, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
