"""Writes notebooks/perception.ipynb from the cell sources below (run after editing them):

    python notebooks/make_perception_notebook.py

Outputs are not stored; tests/python/perception/test_perception_notebook.py executes the notebook with
MATGRASP_NOTEBOOK_QUICK=1 (fewer objects and views), as `jupyter execute` would. Files it writes go
to $MATGRASP_NOTEBOOK_OUT, by default out/ beside it (gitignored).
"""

import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = pathlib.Path(__file__).resolve().parent

CELLS = [
    new_markdown_cell("""# Perception: which object, and where

The robot of Przybylski et al. (Humanoids 2012, Sec. II-B) finds a known object with its stereo
head before grasping it, by the shape-based method of Azad, Asfour and Dillmann (IROS 2009):
silhouettes of each object model over a dense set of rotations, normalised and compressed by
PCA into eigenspaces offline; online, the single-coloured object is segmented in both camera
images, its region centroids triangulated, the normalised region matched in the eigenspaces
for identity and rotation, and the pose refined against both images.

This notebook renders a stereo pair of ARMAR-IIIb's head cameras over a table (MuJoCo), then
shows each stage: the segmentation, the matched view, and the model projected at the estimated
pose. Set `MATGRASP_NOTEBOOK_QUICK=1` for a fast run (the test suite does)."""),
    new_code_cell("""import io, json, os, pathlib, time
import numpy as np
from matplotlib.figure import Figure
from IPython.display import Image, display
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.perception import tabletop  # the rendered table scene (MuJoCo)

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
OUT = pathlib.Path(os.environ.get("MATGRASP_NOTEBOOK_OUT", "out"))  # what this notebook writes (notebooks/out/ is gitignored)
OUT.mkdir(parents=True, exist_ok=True)
from matgrasp.perception import ObjectDatabase, segment, pair_regions
from matgrasp.perception import metrics
from matgrasp.perception.views import normalise, render_direction_contours
from matgrasp.perception.recognition import _query

def show(fig):
    \"\"\"Displays an explicit Figure as a PNG (no pyplot state involved).\"\"\"
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    display(Image(buf.getvalue()))

names = ["mug", "bottle", "box"] if QUICK else list(bundled_objects())
meshes = {}
for n in names:
    m = matgrasp.load_mesh(bundled_objects()[n])
    meshes[n] = (np.asarray(m.vertices), np.asarray(m.faces))
t = time.perf_counter()
db = ObjectDatabase.train(meshes, **(dict(n_directions=200, n_rolls=30) if QUICK else {}))
print(f"trained {len(names)} objects, {len(db.labels)} views in {time.perf_counter() - t:.1f} s")
for o in db.objects:
    print(f"  {o.name:7s} symmetry {o.symmetry.label:11s} diameter {1000 * o.silhouette.diameter:.0f} mm")"""),
    new_markdown_cell("""## A stereo pair

Three objects rest on the table 0.5-0.8 m in front of the robot; colours are drawn at random,
so the colour says where an object is, never which one it is."""),
    new_code_cell("""renderer = tabletop.FrameRenderer(meshes)
stereo = renderer.stereo
scene = [("mug", tabletop.table_pose(-0.10, 0.62, 0.9), tabletop.PALETTE["red"]),
         ("bottle", tabletop.table_pose(0.04, 0.74, 0.0), tabletop.PALETTE["blue"]),
         ("box", tabletop.table_pose(0.12, 0.58, -0.5), tabletop.PALETTE["yellow"])]
left, right = renderer.render(scene)
fig = Figure(figsize=(11, 4))
for ax, img, title in zip(fig.subplots(1, 2), (left, right), ("left eye", "right eye")):
    ax.imshow(img); ax.set_title(title); ax.axis("off")
fig.tight_layout()
show(fig)"""),
    new_markdown_cell("""## Segmentation and stereo pairing

HSV thresholds per colour class, an opening and a closing, connected components; a left and a
right region pair up when they share the colour, lie on each other's epipolar line (here image
rows: the cameras are parallel) and have similar areas."""),
    new_code_cell("""regions_l, regions_r = segment(left), segment(right)
pairs = pair_regions(regions_l, regions_r, stereo)
fig = Figure(figsize=(11, 4))
for ax, img, regions in zip(fig.subplots(1, 2), (left, right), (regions_l, regions_r)):
    labels = np.zeros(img.shape[:2])
    for k, r in enumerate(regions, 1):
        labels[r.mask > 0] = k
    ax.imshow(labels, cmap="tab10", vmin=0, vmax=10, interpolation="nearest")
    for r in regions:
        ax.plot(*r.centroid, "w+", ms=10)
        ax.text(r.centroid[0] + 6, r.centroid[1] - 6, r.colour, color="w", fontsize=8)
    ax.axis("off")
fig.tight_layout()
for a, b in pairs:
    p = stereo.triangulate(a.centroid, b.centroid)[0]
    print(f"{a.colour:7s} left {a.centroid.round(1)} right {b.centroid.round(1)} -> {p.round(3)} m")
show(fig)"""),
    new_markdown_cell("""## Recognition, and the matched view

`recognize` runs the whole chain. Below, for each detection: the region of the left image,
normalised in a virtual camera that looks straight at it (the views were learned on the
optical axis), next to the stored view the eigenspace matched."""),
    new_code_cell("""t = time.perf_counter()
detections = db.recognize(left, right, stereo)
print(f"{1000 * (time.perf_counter() - t):.0f} ms for the stereo pair")
size = db.options.image_size
fig = Figure(figsize=(2.2 * len(detections), 4.4))
axes = fig.subplots(2, len(detections), squeeze=False)
for k, d in enumerate(detections):
    query, _, _ = _query(d.left_region, stereo.left, stereo.triangulate(d.left_region.centroid, d.right_region.centroid)[0], size)
    obj = db.object(d.best_guess)
    view = normalise(render_direction_contours(obj.silhouette, obj.rotations[d.view_index], db.options.focal_px, db.options.distance), size)
    axes[0, k].imshow(query.reshape(size, size), cmap="gray"); axes[0, k].set_title(f"{d.colour} region")
    axes[1, k].imshow(view.reshape(size, size), cmap="gray"); axes[1, k].set_title(f"view of {d.best_guess}")
    for ax in axes[:, k]:
        ax.axis("off")
fig.tight_layout()
show(fig)"""),
    new_markdown_cell("""## The model projected at the estimated pose

The model's outline at the estimate (green), drawn over both images, and the error against the
rendered ground truth (rotation modulo the object's symmetry; translation of the volume
centroid)."""),
    new_code_cell("""from matgrasp.perception._opencv import cv2
truth = {n: pose for n, pose, _ in scene}
shown = [d for d in detections if d.name != "unknown"]
fig = Figure(figsize=(3.2 * len(shown), 6))
axes = fig.subplots(2, len(shown), squeeze=False)
rows = []
for row, (img, cam, side) in enumerate(((left, stereo.left, "left"), (right, stereo.right, "right"))):
    for k, d in enumerate(shown):
        ax = axes[row, k]
        region = d.left_region if side == "left" else d.right_region
        x, y, w, h = region.bbox
        pad = 12
        x0, y0 = max(x - pad, 0), max(y - pad, 0)
        ax.imshow(img[y0:y + h + pad, x0:x + w + pad], extent=(x0 - 0.5, x + w + pad - 0.5, y + h + pad - 0.5, y0 - 0.5))
        mask = db.object(d.name).silhouette.render(np.linalg.inv(cam.pose) @ d.pose, cam.K, (cam.height, cam.width))
        for c in cv2().findContours(mask, cv2().RETR_LIST, cv2().CHAIN_APPROX_NONE)[0]:
            c = np.vstack([c.reshape(-1, 2), c.reshape(-1, 2)[:1]])
            ax.plot(c[:, 0], c[:, 1], "-", color="lime", lw=1.0)
        ax.set_title(f"{d.name}, {side} eye", fontsize=9)
        ax.axis("off")
fig.tight_layout()
for d in detections:
    if d.name in truth:
        obj = db.object(d.name)
        rot = np.degrees(obj.symmetry.rotation_error(d.pose[:3, :3], truth[d.name][:3, :3]))
        trans = 1000 * metrics.centroid_error(d.pose, truth[d.name], obj.silhouette.centroid)
        rows.append(dict(name=d.name, score=d.score, rot_deg=rot, trans_mm=trans))
        print(f"{d.name:7s} score {d.score:.3f}  rotation error {rot:.2f} deg  translation error {trans:.2f} mm")
with open(OUT / "perception_notebook.json", "w") as f:  # read back by the test suite
    json.dump(rows, f)
show(fig)"""),
]


def main():
    for k, cell in enumerate(CELLS):  # stable ids: regenerating changes only what was edited
        cell.id = f"perception-{k}"
    nb = new_notebook(cells=CELLS, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    nbformat.write(nb, HERE / "perception.ipynb")


if __name__ == "__main__":
    main()
