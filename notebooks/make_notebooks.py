"""Writes the notebooks of this folder from the cell sources below (run after editing them):

    python notebooks/make_notebooks.py

Outputs are not stored; the test suite executes both notebooks (tests/python/test_notebooks.py)
with MATGRASP_NOTEBOOK_QUICK=1 for small settings.
"""

import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = pathlib.Path(__file__).resolve().parent

SWEEP = [
    new_markdown_cell("""# Parameter sweep over r_N and r_min

How the neighbourhood radius r_N and the minimum sphere radius r_min = k r_max change the
candidate grasps of the bundled objects (Przybylski et al. 2012, Sec. II-D and Fig. 7). For each
object the medial axis is computed once; the sweep re-runs only the filter, the local symmetry
analysis and the candidate generation, which take milliseconds.

Set `MATGRASP_NOTEBOOK_QUICK=1` for a fast run with fewer samples and objects (the test suite
does)."""),
    new_code_cell("""import json, os, time
import numpy as np
import matplotlib.pyplot as plt
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz import parameter_grid_figure

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
SAMPLES = 5000 if QUICK else 20000
OBJECTS = ["clown", "mug", "star"] if QUICK else list(bundled_objects())
R_N = [0.01, 0.03]
K = [0.0, 0.3, 0.5, 0.7]
mats = {name: matgrasp.medial_axis(matgrasp.load_mesh(bundled_objects()[name]), samples=SAMPLES)
        for name in OBJECTS}
{name: len(ma) for name, ma in mats.items()}"""),
    new_code_cell("""rows = []
for name, ma in mats.items():
    for r_n in R_N:
        for k in K:
            t = time.perf_counter()
            sym = matgrasp.local_symmetry(ma, r_n=r_n, k=k)
            cands = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym)
            seconds = time.perf_counter() - t
            cls = sym.classes
            rows.append(dict(object=name, r_n=r_n, k=k, passed=int(sym.passed.sum()),
                             axis=int(np.sum(cls == "axis")), rim=int(np.sum(cls == "plane_rim")),
                             inside=int(np.sum(cls == "plane_inside")), candidates=len(cands),
                             seconds=seconds))
header = f"{'object':<8}{'r_N':>6}{'k':>5}{'passed':>8}{'axis':>7}{'rim':>7}{'inside':>8}{'cands':>8}{'ms':>8}"
print(header)
for r in rows:
    print(f"{r['object']:<8}{r['r_n']:>6}{r['k']:>5}{r['passed']:>8}{r['axis']:>7}{r['rim']:>7}"
          f"{r['inside']:>8}{r['candidates']:>8}{1000 * r['seconds']:>8.1f}")
with open("parameter_sweep.json", "w") as f:  # read back by the test suite
    json.dump(rows, f)"""),
    new_code_cell("""fig, axes = plt.subplots(1, len(R_N), figsize=(5 * len(R_N), 3.5), sharey=True)
for ax, r_n in zip(np.atleast_1d(axes), R_N):
    for name in mats:
        ys = [r["candidates"] for r in rows if r["object"] == name and r["r_n"] == r_n]
        ax.plot(K, ys, marker="o", label=name)
    ax.set_title(f"r_N = {100 * r_n:g} cm")
    ax.set_xlabel("k (r_min = k r_max)")
    ax.set_yscale("symlog")
np.atleast_1d(axes)[0].set_ylabel("candidates")
np.atleast_1d(axes)[-1].legend(fontsize=8)
plt.show()"""),
    new_markdown_cell("""## The clown, as in the paper's Fig. 7

Rows: r_N = 1 cm and 3 cm; columns: r_min = 0, 0.3, 0.5, 0.7 r_max. Orange rays come from
symmetry axes, green from plane rims; magenta marks show the hand orientation."""),
    new_code_cell("""fig = parameter_grid_figure(mats["clown"], title="clown: approach directions")
plt.show()"""),
    new_markdown_cell("""## Reading the sweep

- **r_min removes the thin parts.** Raising k from 0 to 0.5 drops the spheres of the limbs,
  hat and feet (their radius is a fraction of the torso's), so only the torso keeps candidates:
  the clown goes from candidates all over its body to a few along its torso axis, as in Fig. 7.
  Between 0.5 and 0.7 little changes here: the torso's spheres are all close to r_max.
- **r_N trades detail for robustness.** With r_N = 3 cm a neighbourhood spans several parts, so
  thin limbs next to the body stop looking like clean axes (fewer axis spheres) and more of the
  skeleton reads as plane rims; flat objects (the star, the moon) are rims and insides at any
  r_N, and a larger r_N widens the rim band only slowly (a neighbourhood cut at its centre by the
  rim has rho = 0.28, so only spheres within ~0.15 r_N of a rim classify as rim).
- **Cost.** Every setting takes milliseconds on a computed medial axis: sweeps belong here, on
  one MAT per object, not inside the MAT.

Force-closure counts and epsilon per setting join this table when the grasp test lands."""),
]

QUICKSTART = [
    new_markdown_cell("""# Quickstart

Load an object, compute its medial axis, look at it, generate candidate grasps and save them."""),
    new_code_cell("""import os
import numpy as np
import matplotlib.pyplot as plt
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz import medial_axis_figure, candidates_figure

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
mesh = matgrasp.load_mesh(bundled_objects()["dog"])      # or any OBJ/STL/PLY/... path, units="mm"
report = matgrasp.validate_mesh(mesh)
print(f"closed {report.closed}, volume {report.volume * 1e6:.1f} cm^3, size {report.bbox_max - report.bbox_min} m")"""),
    new_code_cell("""ma = matgrasp.medial_axis(mesh, samples=5000 if QUICK else 20000, seed=0)
print(len(ma), "spheres;", int(np.sum(ma.object_angles >= np.deg2rad(120))), "with alpha_o >= 120 deg")
medial_axis_figure(ma, title="dog: medial spheres (red small, blue big)")
plt.show()"""),
    new_code_cell("""sym = matgrasp.local_symmetry(ma, r_n=0.01)
cands = matgrasp.candidate_grasps(ma, r_n=0.01, symmetry=sym, spread=0.01)
print(len(cands), "candidates:", dict(zip(*np.unique(cands.classes, return_counts=True))))
candidates_figure(ma, sym, cands, title="dog: candidates, one seed sphere per 1 cm cube")
plt.show()"""),
    new_code_cell("""np.savez("dog_candidates.npz", targets=cands.targets, approaches=cands.approaches,
         orientations=cands.orientations, classes=cands.classes, sphere_index=cands.sphere_index)
back = np.load("dog_candidates.npz")
assert np.array_equal(back["targets"], cands.targets)
back["targets"].shape"""),
]


def write(name, cells):
    nb = new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    nbformat.write(nb, HERE / name)


if __name__ == "__main__":
    write("parameter_sweep.ipynb", SWEEP)
    write("quickstart.ipynb", QUICKSTART)
    print("wrote parameter_sweep.ipynb, quickstart.ipynb")
