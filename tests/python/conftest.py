import os
import pathlib
import sys

import pytest

# Headless rendering for every test, whichever imports mujoco first (the simulator sets it
# too, but only if it is imported before mujoco is).
os.environ.setdefault("MUJOCO_GL", "egl")

sys.path.insert(0, os.path.dirname(__file__))  # the analytic shapes module
# The object generator is a development tool in data/generator, not installed code.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "data"))

# Real meshes made by others live beside the checkout for developers and CI only.
SHARED_MESHES = pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "meshes"


def shared_mesh_paths():
    if not SHARED_MESHES.is_dir():
        return []
    return sorted(p for p in SHARED_MESHES.iterdir() if p.suffix in (".obj", ".off"))


@pytest.fixture
def shared_meshes():
    paths = shared_mesh_paths()
    if not paths:
        pytest.skip("../shared/meshes is not present (developer and CI machines only)")
    return paths


@pytest.fixture(autouse=True)
def _ctrl_c_reaches_python():
    """Tests that press Ctrl-C (SIGINT) need Python's KeyboardInterrupt handler. A runner
    started in the background of a non-interactive shell inherits SIGINT ignored, and Python
    then installs no handler (nor do the processes it starts, which keep the ignored signal
    across exec). Installing the handler here makes those tests independent of how the suite
    was launched: children get the default action back on exec."""
    import signal
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)
