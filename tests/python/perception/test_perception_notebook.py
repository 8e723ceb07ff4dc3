"""The perception notebook runs top to bottom (quick settings) as a user runs it (notebook_run:
no source checkout, the rendered scene from matgrasp.perception.tabletop) and finds what it
shows."""

import json
import os

import pytest

from notebook_run import run_notebook

pytest.importorskip("nbformat")
pytest.importorskip("nbclient")
pytest.importorskip("cv2")
pytest.importorskip("mujoco")


def test_perception_notebook_finds_the_three_objects(tmp_path, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", os.environ.get("MUJOCO_GL", "egl"))
    run_notebook("perception.ipynb", tmp_path, monkeypatch)
    rows = json.loads((tmp_path / "perception_notebook.json").read_text())
    assert sorted(r["name"] for r in rows) == ["bottle", "box", "mug"]
    for r in rows:
        assert r["rot_deg"] < 3.0 and r["trans_mm"] < 4.0, r
