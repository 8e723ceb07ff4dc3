"""The reachability map execution's grasp selection filters with: built once, cached by the
robot's URDF and the settings, rebuilt when the file is unreadable."""

import numpy as np
import pytest

import matgrasp.robot.execution_map as em
from matgrasp.execution.sequence import ExecutionOptions
from matgrasp.robot import FoldedReachabilityMap, load_robot


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MATGRASP_CACHE", str(tmp_path))
    monkeypatch.setattr(em, "_loaded", {})
    return tmp_path


def test_the_map_is_built_once_then_loaded_from_the_cache(cache):
    robot = load_robot()
    said = []
    m = em.execution_map(robot, joint_samples=20_000, say=said.append)
    path = em.execution_map_path(robot, joint_samples=20_000)
    assert path.is_file() and path.is_relative_to(cache / "reachability")
    assert len(said) == 1 and str(path) in said[0] and "0.02 M joint samples" in said[0]
    assert em.execution_map(robot, joint_samples=20_000, say=said.append) is m and len(said) == 1
    em._loaded.clear()                                   # a new process: from the file, not built
    back = em.execution_map(robot, joint_samples=20_000, say=said.append)
    assert len(said) == 1 and back is not m
    assert np.array_equal(back.keys, m.keys) and np.array_equal(back.sectors, m.sectors)
    # the same samples as FoldedReachabilityMap.build with that seed
    direct = FoldedReachabilityMap.build(robot, joint_samples=20_000, resolution=em.EXECUTION_MAP_RESOLUTION)
    assert np.array_equal(direct.keys, m.keys)
    # other settings, another file
    assert em.execution_map_path(robot, joint_samples=30_000) != path


def test_an_unreadable_cached_map_is_built_again(cache):
    robot = load_robot()
    path = em.execution_map_path(robot, joint_samples=20_000)
    path.parent.mkdir(parents=True)
    path.write_bytes(b"not an npz")
    said = []
    m = em.execution_map(robot, joint_samples=20_000, say=said.append)
    assert len(said) == 1 and len(m.keys) > 0
    assert FoldedReachabilityMap.load(path).keys.shape == m.keys.shape   # the file was replaced


def test_execution_options_check_the_map_samples():
    assert ExecutionOptions().reachability_map_samples == em.EXECUTION_MAP_SAMPLES
    assert ExecutionOptions(reachability_map_samples=0).reachability_map_samples == 0
    for bad in (-1, 2.5):
        with pytest.raises(ValueError, match="reachability_map_samples"):
            ExecutionOptions(reachability_map_samples=bad)
