"""notebooks/robot.ipynb runs top to bottom (quick settings) as a user runs it (notebook_run),
is its generator's output, and selects grasps of the bottle on the table."""

import json

import pytest

from notebook_run import run_notebook

pytest.importorskip("pinocchio")
pytest.importorskip("nbformat")
pytest.importorskip("nbclient")


def test_robot_notebook(tmp_path, monkeypatch):
    run_notebook("robot.ipynb", tmp_path, monkeypatch)
    assert (tmp_path / "robot_reachability_slice.png").stat().st_size > 10_000
    assert (tmp_path / "robot_selected_grasps.png").stat().st_size > 10_000
    out = json.loads((tmp_path / "robot_notebook.json").read_text())
    assert out["selected"] > 0 and out["best_epsilon"] > 0
    assert out["selected_with_map"] <= out["selected"] + 0  # the map only removes
    assert sum(out["dropped"].values()) + out["selected"] == out["grasps"]
