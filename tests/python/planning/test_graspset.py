"""GraspSet persistence: lossless in both formats, atomic on failure."""

import json
import os

import numpy as np
import pytest

from matgrasp.planning.graspset import GraspSet


def random_set(g=7, d=8, seed=0):
    rng = np.random.default_rng(seed)
    counts = rng.integers(0, 5, g)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    c = int(offsets[-1])
    eps = rng.random(g)
    eps[1] = 0.0
    vol = rng.random(g)
    vol[2] = np.nan  # the fast epsilon method gives no volume
    return GraspSet(poses=rng.normal(size=(g, 4, 4)), joint_values=rng.random((g, d)), epsilon=eps,
                    volume=vol, force_closure=eps > 0, status=np.array(["force_closure", "not_force_closure"] + ["no_contact"] * (g - 2)),
                    candidate=rng.integers(0, 100, g), targets=rng.normal(size=(g, 3)),
                    approaches=rng.normal(size=(g, 3)), orientations=rng.normal(size=(g, 3)),
                    contact_offsets=offsets, contact_points=rng.normal(size=(c, 3)),
                    contact_normals=rng.normal(size=(c, 3)), dof_names=[f"j{i}" for i in range(d)],
                    info={"mu": 0.5, "r_n": 0.01, "timings": {"mat": 0.25}})


def same(a, b):
    for k in ("poses", "joint_values", "epsilon", "volume", "targets", "contact_points"):
        assert np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True), k
    assert np.array_equal(a.status, b.status) and np.array_equal(a.force_closure, b.force_closure)
    assert a.dof_names == b.dof_names and a.info == b.info


@pytest.mark.parametrize("suffix", [".json", ".npz"])
def test_round_trip_is_bit_exact(tmp_path, suffix):
    s = random_set()
    path = s.save(tmp_path / ("grasps" + suffix))
    same(s, GraspSet.load(path))


def test_json_is_readable(tmp_path):
    s = random_set()
    d = json.loads((s.save(tmp_path / "g.json") and (tmp_path / "g.json")).read_text())
    assert d["format"] == "matgrasp.GraspSet/1" and d["info"]["mu"] == 0.5
    assert d["epsilon"]["shape"] == [7]


def test_failed_save_leaves_the_old_file_and_no_partial(tmp_path, monkeypatch):
    path = tmp_path / "g.json"
    random_set(seed=1).save(path)
    before = path.read_bytes()
    bad = random_set(seed=2)
    bad.info = {"not serialisable": object()}
    with pytest.raises(TypeError):
        bad.save(path)
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["g.json"]


def test_best_and_contacts():
    s = random_set()
    best = s.best(3)
    assert np.all(s.force_closure[best]) and np.all(np.diff(s.epsilon[best]) <= 0)
    p, n = s.contacts(3)
    assert p.shape == n.shape == (s.contact_offsets[4] - s.contact_offsets[3], 3)


def test_bad_paths(tmp_path):
    with pytest.raises(ValueError, match="json or .npz"):
        random_set().save(tmp_path / "g.txt")
    (tmp_path / "x.json").write_text(json.dumps({"format": "other"}))
    with pytest.raises(ValueError, match="not a"):
        GraspSet.load(tmp_path / "x.json")


def test_subset_keeps_rows_and_their_contacts():
    import matgrasp
    from matgrasp.resources import bundled_objects
    gs = matgrasp.plan_grasps(bundled_objects()["box"], samples=3000, max_seeds=3)
    rows = gs.best(3)[::-1]
    sub = gs.subset(rows)
    assert len(sub) == len(rows)
    for k, g in enumerate(rows):
        assert np.array_equal(sub.poses[k], gs.poses[g]) and sub.epsilon[k] == gs.epsilon[g]
        for a, b in zip(sub.contacts(k), gs.contacts(g)):
            assert np.array_equal(a, b)
    assert len(gs.subset(gs.force_closure)) == int(gs.force_closure.sum())
    assert sub.info["object"] == gs.info["object"]
