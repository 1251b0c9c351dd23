"""Sweeps Subdivision 43's edge weight w1 and plots how the faces' areas spread.

The counts of faces do not move with a weight (only corner counts set them); their sizes do. Each
variant is compiled with `defines`, as `anygeo-run -D w1=...` does, run to generation 5 into numpy
arrays, and measured with numpy.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_weights.py [out.png]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # a file, not a window: this runs headless too
import matplotlib.pyplot as plt
import numpy as np

import anygeo

RULES = pathlib.Path(__file__).resolve().parents[2] / "rules" / "q12_t9_p2_o10.rules"


def face_areas(mesh):
    """Each face's area in the xy plane (the shoelace formula), vectorised over the faces."""
    corners = mesh.face_corners.astype(np.int64)
    following = np.arange(len(corners)) + 1
    last = mesh.face_starts + mesh.face_sizes - 1
    following[last] = mesh.face_starts  # each face's last corner is followed by its first
    x, y = mesh.positions[corners, 0], mesh.positions[corners, 1]
    cross = x * y[following] - x[following] * y
    return 0.5 * np.abs(np.add.reduceat(cross, mesh.face_starts.astype(np.int64)))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "sweep_weights.png"
    program = anygeo.compile(RULES)
    w1 = next(p for p in program.params if p.name == "w1")
    weights = np.linspace(0.5, 0.8, 7)
    areas = []
    for w in weights:
        mesh = anygeo.compile(RULES, defines={"w1": w}).run(5)
        areas.append(face_areas(mesh))
        print(f"w1 = {w:.2f}: {len(mesh)} faces, median area {np.median(areas[-1]):.2e}, total {areas[-1].sum():.4f}")

    figure, axes = plt.subplots(figsize=(8, 4.5))
    axes.boxplot(areas, labels=[f"{w:.2f}" for w in weights], showfliers=False)
    axes.set_yscale("log")
    axes.set_xlabel(f"w1 (the file's default {w1.default:.2f}, range {w1.min:g} .. {w1.max:g})")
    axes.set_ylabel("face area (xy), generation 5")
    axes.set_title("Subdivision 43: the spread of face areas along w1")
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
