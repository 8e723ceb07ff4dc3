"""Writes the notebooks of this folder from the cell sources below (run after editing them):

    python notebooks/make_notebooks.py

Outputs are not stored; the test suite executes both notebooks (tests/python/test_notebooks.py)
with MATGRASP_NOTEBOOK_QUICK=1 for small settings, as `jupyter execute` would (the kernel in this
folder, no source checkout on the path). Files the notebooks write go to $MATGRASP_NOTEBOOK_OUT,
by default out/ beside them (gitignored).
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
    new_code_cell("""%matplotlib inline
import json, os, pathlib, time
import numpy as np
import matplotlib.pyplot as plt
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz import parameter_grid_figure

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
OUT = pathlib.Path(os.environ.get("MATGRASP_NOTEBOOK_OUT", "out"))  # what this notebook writes (notebooks/out/ is gitignored)
OUT.mkdir(parents=True, exist_ok=True)
SAMPLES = 5000 if QUICK else 20000
OBJECTS = ["clown", "mug", "star"] if QUICK else list(bundled_objects())
R_N = [0.01, 0.03]
K = [0.0, 0.3, 0.5, 0.7]
mats = {name: matgrasp.medial_axis(matgrasp.load_mesh(bundled_objects()[name]), samples=SAMPLES)
        for name in OBJECTS}
{name: len(ma) for name, ma in mats.items()}"""),
    new_code_cell("""hand = matgrasp.load_hand("armar3_right")
MAX_SEEDS = 8 if QUICK else 32   # candidates are tested on an even spread of seed spheres
rows = []
for name, ma in mats.items():
    prepared = matgrasp.prepare(matgrasp.load_mesh(bundled_objects()[name]))  # queries and BVH built once
    for r_n in R_N:
        for k in K:
            t = time.perf_counter()
            sym = matgrasp.local_symmetry(ma, r_n=r_n, k=k)
            every = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym)
            cands = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym, max_seeds=MAX_SEEDS)
            t_cand = time.perf_counter() - t
            t = time.perf_counter()
            tested = matgrasp.try_grasps(prepared, hand, cands, mu=0.5)
            t_test = time.perf_counter() - t
            eps = tested.epsilon[tested.force_closure]
            cls = sym.classes
            rows.append(dict(object=name, r_n=r_n, k=k, passed=int(sym.passed.sum()),
                             axis=int(np.sum(cls == "axis")), rim=int(np.sum(cls == "plane_rim")),
                             candidates=len(every), tested=len(cands), closure=int(len(eps)),
                             best=float(eps.max()) if len(eps) else 0.0,
                             median=float(np.median(eps)) if len(eps) else 0.0,
                             seconds=t_cand + t_test))
print(f"{'object':<8}{'r_N':>6}{'k':>5}{'passed':>8}{'axis':>6}{'rim':>6}{'cands':>7}{'tested':>7}"
      f"{'closure':>8}{'best':>8}{'median':>8}{'s':>6}")
for r in rows:
    print(f"{r['object']:<8}{r['r_n']:>6}{r['k']:>5}{r['passed']:>8}{r['axis']:>6}{r['rim']:>6}"
          f"{r['candidates']:>7}{r['tested']:>7}{r['closure']:>8}{r['best']:>8.3f}{r['median']:>8.3f}{r['seconds']:>6.2f}")
with open(OUT / "parameter_sweep.json", "w") as f:  # read back by the test suite
    json.dump(rows, f)"""),
    new_code_cell("""fig, axes = plt.subplots(2, len(R_N), figsize=(5 * len(R_N), 6.5), sharex=True)
for col, r_n in enumerate(R_N):
    for name in mats:
        sel = [r for r in rows if r["object"] == name and r["r_n"] == r_n]
        axes[0, col].plot(K, [r["candidates"] for r in sel], marker="o", label=name)
        axes[1, col].plot(K, [r["best"] for r in sel], marker="o", label=name)
    axes[0, col].set_title(f"r_N = {100 * r_n:g} cm")
    axes[0, col].set_yscale("symlog")
    axes[1, col].set_xlabel("k (r_min = k r_max)")
axes[0, 0].set_ylabel("candidates")
axes[1, 0].set_ylabel("best epsilon (tested seeds)")
axes[0, -1].legend(fontsize=8)
plt.show()"""),
    new_markdown_cell("""## The clown, as in the paper's Fig. 7

Rows: r_N = 1 cm and 3 cm; columns: r_min = 0, 0.3, 0.5, 0.7 r_max. Orange rays come from
symmetry axes, green from plane rims; magenta marks show the hand orientation."""),
    new_code_cell("""clown = matgrasp.load_mesh(bundled_objects()["clown"])
parameter_grid_figure(mats["clown"], title="clown: approach directions", mesh=clown)"""),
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
- **Force closure.** The tested candidates are an even spread of at most MAX_SEEDS seed spheres
  (8 candidates per axis seed, 2 per rim seed). Axis grasps around thick round parts (bottle
  body, torso, legs) close most often and score the best epsilon; rim grasps on flat objects
  (moon, star) close less often and score lower, since the hand meets a thin edge.
- **Cost.** The candidate stage takes milliseconds on a computed medial axis and the grasp trial
  about 2-4 ms per candidate: sweeps belong here, on one MAT per object."""),
]

QUICKSTART = [
    new_markdown_cell("""# Quickstart

Load an object, compute its medial axis, look at it, generate candidate grasps and save them."""),
    new_code_cell("""%matplotlib inline
import os, pathlib
import numpy as np
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz import medial_axis_figure, candidates_figure, grasp_figure, interactive_view

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
OUT = pathlib.Path(os.environ.get("MATGRASP_NOTEBOOK_OUT", "out"))  # what this notebook writes (notebooks/out/ is gitignored)
OUT.mkdir(parents=True, exist_ok=True)
mesh = matgrasp.load_mesh(bundled_objects()["dog"])      # or any OBJ/STL/PLY/... path, units="mm"
report = matgrasp.validate_mesh(mesh)
print(f"closed {report.closed}, volume {report.volume * 1e6:.1f} cm^3, size {report.bbox_max - report.bbox_min} m")"""),
    new_code_cell("""ma = matgrasp.medial_axis(mesh, samples=5000 if QUICK else 20000, seed=0)
print(ma, "|", int(np.sum(ma.object_angles >= np.deg2rad(120))), "with alpha_o >= 120 deg")
medial_axis_figure(ma, title="dog: medial spheres")"""),
    new_code_cell("""sym = matgrasp.local_symmetry(ma, r_n=0.01)
cands = matgrasp.candidate_grasps(ma, r_n=0.01, symmetry=sym, spread=0.01)
print(sym)
print(cands, dict(zip(*np.unique(cands.classes, return_counts=True))))
candidates_figure(ma, sym, cands, title="dog: candidates, one seed sphere per 1 cm cube", mesh=mesh)"""),
    new_markdown_cell("""Plan grasps with the ARMAR-IIIb hand (the medial axis computed above is reused) and
draw any of them; then turn the object, its skeleton and the best grasps around in 3D."""),
    new_code_cell("""gs = matgrasp.plan_grasps(mesh, hand="armar3_right", medial_axis=ma, max_seeds=16 if QUICK else 64)
print(gs)
grasp_figure(mesh, matgrasp.load_hand("armar3_right"), gs, indices=gs.best(4), columns=2)"""),
    new_code_cell("""interactive_view(mesh, ma, cands, gs, matgrasp.load_hand("armar3_right"), title="dog")"""),
    new_code_cell("""np.savez(OUT / "dog_candidates.npz", targets=cands.targets, approaches=cands.approaches,
         orientations=cands.orientations, classes=cands.classes, sphere_index=cands.sphere_index)
back = np.load(OUT / "dog_candidates.npz")
assert np.array_equal(back["targets"], cands.targets)
back["targets"].shape"""),
]


def write(name, cells):
    for k, cell in enumerate(cells):  # stable ids: regenerating changes only what was edited
        cell.id = f"{pathlib.Path(name).stem}-{k}"
    nb = new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    nbformat.write(nb, HERE / name)


if __name__ == "__main__":
    write("parameter_sweep.ipynb", SWEEP)
    write("quickstart.ipynb", QUICKSTART)
    print("wrote parameter_sweep.ipynb, quickstart.ipynb")
