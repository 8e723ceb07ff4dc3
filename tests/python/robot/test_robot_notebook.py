"""notebooks/robot.ipynb runs top to bottom (quick settings), is its generator's output, and
selects grasps of the bottle on the table."""

import json
import pathlib

import pytest

pytest.importorskip("pinocchio")
nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOKS = pathlib.Path(__file__).resolve().parents[3] / "notebooks"


def test_robot_notebook(tmp_path, monkeypatch):
    monkeypatch.setenv("MATGRASP_NOTEBOOK_QUICK", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = nbformat.read(NOTEBOOKS / "robot.ipynb", as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    assert (tmp_path / "robot_reachability_slice.png").stat().st_size > 10_000
    assert (tmp_path / "robot_selected_grasps.png").stat().st_size > 10_000
    out = json.loads((tmp_path / "robot_notebook.json").read_text())
    assert out["selected"] > 0 and out["best_epsilon"] > 0
    assert out["selected_with_map"] <= out["selected"] + 0  # the map only removes
    assert sum(out["dropped"].values()) + out["selected"] == out["grasps"]
