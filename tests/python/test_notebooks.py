"""The notebooks run top to bottom (small settings) and show what their text claims."""

import json
import os
import pathlib

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOKS = pathlib.Path(__file__).resolve().parents[2] / "notebooks"


def run(name, tmp_path):
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    os.environ["MATGRASP_NOTEBOOK_QUICK"] = "1"
    # No MPLBACKEND here: the kernel must use its inline backend, as a user's does.
    os.environ.pop("MPLBACKEND", None)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    return nb


def figure_cells(nb, call):
    return [c for c in nb.cells if c.cell_type == "code" and call in c.source]


def has_image(cell):
    return any("image/png" in o.get("data", {}) for o in cell.get("outputs", []))


def test_quickstart(tmp_path):
    nb = run("quickstart.ipynb", tmp_path)
    assert (tmp_path / "dog_candidates.npz").exists()
    # Every figure cell shows its figure inline (a backend switch would leave them empty).
    for call in ("medial_axis_figure(", "candidates_figure(", "grasp_figure("):
        cells = figure_cells(nb, call)
        assert cells and all(has_image(c) for c in cells), call
    # The interactive view renders as plotly output.
    (view,) = figure_cells(nb, "interactive_view(mesh")
    assert any("application/vnd.plotly.v1+json" in o.get("data", {}) or "text/html" in o.get("data", {})
               for o in view.outputs)


def test_parameter_sweep_shows_the_radius_filter_effect(tmp_path):
    nb = run("parameter_sweep.ipynb", tmp_path)
    for call in ("parameter_grid_figure(mats", "plt.subplots("):
        cells = figure_cells(nb, call)
        assert cells and all(has_image(c) for c in cells), call
    rows = json.loads((tmp_path / "parameter_sweep.json").read_text())
    by = {(r["object"], r["r_n"], r["k"]): r for r in rows}
    # A larger r_min only removes spheres: the filtered count never grows with k.
    for obj in {r["object"] for r in rows}:
        for r_n in (0.01, 0.03):
            passed = [by[(obj, r_n, k)]["passed"] for k in (0.0, 0.3, 0.5, 0.7)]
            assert passed == sorted(passed, reverse=True), (obj, r_n, passed)
    # The clown loses its limbs: far fewer candidates at k = 0.5 than at k = 0.
    assert by[("clown", 0.01, 0.5)]["candidates"] < 0.5 * by[("clown", 0.01, 0.0)]["candidates"]
    # Tested grasps: the clown's default setting finds force-closure grasps; counts add up.
    assert by[("clown", 0.01, 0.0)]["closure"] > 0
    assert all(0 <= r["closure"] <= r["tested"] <= r["candidates"] for r in rows)
    assert all((r["best"] > 0) == (r["closure"] > 0) and r["median"] <= r["best"] for r in rows)
