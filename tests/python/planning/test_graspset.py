"""GraspSet persistence: lossless in both formats, atomic on failure."""

import json
import os
import re

import numpy as np
import pytest

import matgrasp
from matgrasp.planning.graspset import GraspSet
from matgrasp.resources import bundled_objects


def random_set(g=7, d=8, seed=0):
    rng = np.random.default_rng(seed)
    counts = rng.integers(0, 5, g)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    c = int(offsets[-1])
    eps = rng.random(g)
    eps[1] = 0.0
    vol = rng.random(g)
    vol[2] = np.nan  # the fast epsilon method gives no volume
    poses = np.tile(np.eye(4), (g, 1, 1))  # rigid: GraspSet.load refuses anything else
    for k in range(g):
        q, r = np.linalg.qr(rng.normal(size=(3, 3)))
        q *= np.sign(np.diag(r))
        poses[k, :3, :3] = q if np.linalg.det(q) > 0 else -q
        poses[k, :3, 3] = rng.normal(size=3) * 0.1
    return GraspSet(poses=poses, joint_values=rng.random((g, d)), epsilon=eps,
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


def _saved(tmp_path):
    import json as _json
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(mesh, seed=0, samples=4000, max_seeds=4)
    path = tmp_path / "g.json"
    gs.save(path)
    return path, _json.loads(path.read_text())


@pytest.mark.parametrize("edit,message", [
    (lambda d: d["poses"].update(data=[2.0] * len(d["poses"]["data"])), r"poses: grasp 0 is not a rigid transform"),
    (lambda d: d["poses"]["data"].__setitem__(3, 1e9), r"poses: grasp 0 lies 1e\+09 m from the object"),
    (lambda d: d["poses"]["data"].__setitem__(0, float("nan")), r"poses: not finite at \[0, 0, 0\]"),
    (lambda d: d["epsilon"].update(data=d["epsilon"]["data"][:-1], shape=[len(d["epsilon"]["data"]) - 1]),
     r"epsilon: expected shape \(\d+,\) for \d+ grasps, got \(\d+,\)"),
    (lambda d: d.pop("joint_values"), r"missing field 'joint_values'"),
    (lambda d: d["status"].__setitem__(0, "held"), r"status: 'held' is not a grasp status; expected one of force_closure, "),
])
def test_hand_edited_grasp_sets_are_refused_naming_file_and_field(tmp_path, edit, message):
    import json as _json
    path, d = _saved(tmp_path)
    edit(d)
    path.write_text(_json.dumps(d))
    with pytest.raises(ValueError, match=f"^{re.escape(str(path))}: {message}"):
        GraspSet.load(path)


def test_grasp_set_files_that_are_not_grasp_sets_are_refused(tmp_path):
    p = tmp_path / "list.json"
    p.write_text("[1, 2]")
    with pytest.raises(ValueError, match=f"^{re.escape(str(p))}: not a matgrasp.GraspSet/1 file"):
        GraspSet.load(p)
    p.write_text('{"format": ')
    with pytest.raises(ValueError, match=f"^{re.escape(str(p))}: not valid JSON \\(line 1"):
        GraspSet.load(p)
