"""The notebooks run top to bottom (small settings) as a user runs them (notebook_run: the kernel
in notebooks/, a plain install's environment, no files left behind) and show what their text
claims."""

import json

import pytest

from notebook_run import run_notebook

pytest.importorskip("nbformat")
pytest.importorskip("nbclient")


def run(name, tmp_path, monkeypatch):
    return run_notebook(name, tmp_path, monkeypatch)


def figure_cells(nb, call):
    return [c for c in nb.cells if c.cell_type == "code" and call in c.source]


def has_image(cell):
    return any("image/png" in o.get("data", {}) for o in cell.get("outputs", []))


def test_quickstart(tmp_path, monkeypatch):
    nb = run("quickstart.ipynb", tmp_path, monkeypatch)
    assert (tmp_path / "dog_candidates.npz").exists()
    # Every figure cell shows its figure inline (a backend switch would leave them empty).
    for call in ("medial_axis_figure(", "candidates_figure(", "grasp_figure("):
        cells = figure_cells(nb, call)
        assert cells and all(has_image(c) for c in cells), call
    # The interactive view renders as plotly output.
    (view,) = figure_cells(nb, "interactive_view(mesh")
    assert any("application/vnd.plotly.v1+json" in o.get("data", {}) or "text/html" in o.get("data", {})
               for o in view.outputs)


def test_parameter_sweep_shows_the_radius_filter_effect(tmp_path, monkeypatch):
    nb = run("parameter_sweep.ipynb", tmp_path, monkeypatch)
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


def test_hands_notebook_plans_and_tests_every_bundled_hand(tmp_path, monkeypatch):
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import matgrasp
    nb = run("hands.ipynb", tmp_path, monkeypatch)
    (bars,) = figure_cells(nb, "ax.bar(")
    assert has_image(bars)
    out = json.loads((tmp_path / "hands_notebook.json").read_text())
    hands = {r["hand"] for r in out["plans"]}
    assert hands == set(matgrasp.bundled_hands())
    # every bundled hand plans force-closure grasps of the bottle (docs/hands.md: 162-200 of 246 at
    # the defaults), and the counts add up
    assert all(r["force_closure"] > 0 for r in out["plans"] if r["object"] == "bottle")
    assert all(0 <= r["force_closure"] <= r["tried"] for r in out["plans"])
    # two drawn force-closure grasps per hand and object, each judged; the bottle's hold under
    # the six forces for every hand (docs/hands.md: 10/10 per hand with this contact model)
    assert all(len(v) == 2 for k, v in out["held"].items() if k.endswith("/bottle"))
    assert all(all(v) for k, v in out["held"].items() if k.endswith("/bottle"))


GENERATED = [("make_notebooks.py", "SWEEP", "parameter_sweep.ipynb"),
             ("make_notebooks.py", "QUICKSTART", "quickstart.ipynb"),
             ("make_robot_notebook.py", "CELLS", "robot.ipynb"),
             ("make_perception_notebook.py", "CELLS", "perception.ipynb"),
             ("make_hands_notebook.py", "CELLS", "hands.ipynb")]


@pytest.mark.parametrize("generator, cells, name", GENERATED)
def test_notebooks_are_their_generators_output_and_need_no_checkout(generator, cells, name):
    import importlib.util

    import nbformat
    from notebook_run import NOTEBOOKS
    spec = importlib.util.spec_from_file_location(f"_gen_{generator[:-3]}", NOTEBOOKS / generator)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    stored = nbformat.read(NOTEBOOKS / name, as_version=4)
    want = [(c.cell_type, c.source) for c in getattr(module, cells)]
    assert [(c.cell_type, c.source) for c in stored.cells] == want, f"regenerate {name}: python notebooks/{generator}"
    assert not any(c.get("outputs") for c in stored.cells), f"{name} stores outputs"
    # A plain install has no tests/ folder: nothing may reach into the source checkout.
    code = "\n".join(c.source for c in stored.cells if c.cell_type == "code")
    for word in ("MATGRASP_SOURCE_ROOT", "sys.path", "perception_frames", "data_dir().parent", "tests/"):
        assert word not in code, (name, word)
