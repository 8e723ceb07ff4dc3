"""The perception notebook runs top to bottom (quick settings) and finds what it shows."""

import json
import os
import pathlib

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("cv2")
pytest.importorskip("mujoco")

ROOT = pathlib.Path(__file__).resolve().parents[3]
NOTEBOOK = ROOT / "notebooks" / "perception.ipynb"


def test_perception_notebook_finds_the_three_objects(tmp_path, monkeypatch):
    monkeypatch.setenv("MATGRASP_NOTEBOOK_QUICK", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("MUJOCO_GL", os.environ.get("MUJOCO_GL", "egl"))
    # the kernel starts in tmp_path: it finds the rendered test scene through the checkout
    monkeypatch.setenv("MATGRASP_SOURCE_ROOT", str(ROOT))
    import matgrasp
    package_parent = str(pathlib.Path(matgrasp.__file__).resolve().parents[1])
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [package_parent, os.environ.get("PYTHONPATH")])))
    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    rows = json.loads((tmp_path / "perception_notebook.json").read_text())
    assert sorted(r["name"] for r in rows) == ["bottle", "box", "mug"]
    for r in rows:
        assert r["rot_deg"] < 3.0 and r["trans_mm"] < 4.0, r
