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



# With MATGRASP_REQUIRE_EXTRAS=1 (scripts/test, which installs every extra) a test or module
# skipped because an import failed fails the run: an extra that is installed but does not
# import, or an import error inside matgrasp that a skip would hide.
_IMPORT_SKIPS = []


def _import_skip(report) -> None:
    if report.skipped and os.environ.get("MATGRASP_REQUIRE_EXTRAS"):
        why = str(report.longrepr)
        if "could not import" in why or "not installed" in why:
            _IMPORT_SKIPS.append(f"{report.nodeid}: {why}")


def pytest_collectreport(report):
    _import_skip(report)


def pytest_runtest_logreport(report):
    _import_skip(report)


def pytest_sessionfinish(session, exitstatus):
    if _IMPORT_SKIPS:
        print("\nskipped on an import although every extra is installed (MATGRASP_REQUIRE_EXTRAS):")
        for line in _IMPORT_SKIPS:
            print("  " + line)
        session.exitstatus = 1
