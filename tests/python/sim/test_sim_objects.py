"""Simulator objects: convex decomposition cached by content hash, shipped decompositions of the
bundled objects, mass from volume, and a mug that is open at the top."""

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import sim_object, convex_decomposition
from matgrasp.sim._mujoco import mujoco
from matgrasp.sim.objects import mesh_volume, shipped_dir


def cube(side=0.04):
    v = np.array([[x, y, z] for x in (0, side) for y in (0, side) for z in (0, side)], float)
    f = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return matgrasp.load_mesh((v, f))


def test_decomposition_is_cached_by_content_hash(tmp_path, monkeypatch):
    pytest.importorskip("vhacdx")
    monkeypatch.setenv("MATGRASP_CACHE", str(tmp_path))
    mesh = cube()
    first = convex_decomposition(mesh, method="vhacd")
    assert first.source == "computed"
    files = list((tmp_path / "decompositions").glob("*.npz"))
    assert [f.name for f in files] == [f"{matgrasp.mesh_hash(mesh)}-vhacd.npz"]
    again = convex_decomposition(mesh, method="vhacd")
    assert again.source == "cache" and len(again) == len(first)
    for a, b in zip(first.parts, again.parts):
        np.testing.assert_allclose(a, b, atol=1e-7)   # stored as float32: 0.1 um at 1 m
    # a cube is its own convex hull: every part lies within it
    allp = np.vstack(again.parts)
    assert allp.min() > -1e-4 and allp.max() < 0.04 + 1e-4


def test_bundled_objects_have_shipped_decompositions():
    total = 0
    for name, path in bundled_objects().items():
        d = convex_decomposition(matgrasp.load_mesh(path))
        assert d.source == "shipped", name
        assert (shipped_dir() / f"{name}-{d.mesh_hash}-{d.method}.npz").is_file()
        total += (shipped_dir() / f"{name}-{d.mesh_hash}-{d.method}.npz").stat().st_size
    assert total < 5e6


def test_mass_is_volume_times_density():
    mesh = matgrasp.load_mesh(bundled_objects()["box"])     # a 100 x 60 x 40 mm box
    obj = sim_object(mesh, "box", density=500.0)
    assert abs(mesh_volume(mesh) - 0.1 * 0.06 * 0.04) < 0.01 * 0.1 * 0.06 * 0.04
    a, body, assets = obj.mjcf()
    m = mujoco.MjModel.from_xml_string(f'<mujoco><default><default class="object_collision"><geom/></default></default>'
                                       f"<asset>{a}</asset><worldbody>{body}</worldbody></mujoco>", assets)
    b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object")
    assert abs(m.body_mass[b] - 500.0 * mesh_volume(mesh)) < 1e-3 * m.body_mass[b]


def test_ball_dropped_into_the_mug_reaches_its_floor():
    """A convex hull would put a lid on the mug; the decomposition keeps it open."""
    mesh = matgrasp.load_mesh(bundled_objects()["mug"])
    obj = sim_object(mesh, "mug")
    a, body, assets = obj.mjcf()
    body = body.replace('<freejoint name="object_free"/>', "")    # the mug stays put
    xml = f"""<mujoco><option timestep="0.002"/><default><default class="object_collision"><geom/></default></default>
    <asset>{a}</asset><worldbody>{body}
    <body name="ball" pos="0 0 0.15"><freejoint/><geom type="sphere" size="0.01" density="1000"/></body>
    </worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml, assets)
    d = mujoco.MjData(m)
    for _ in range(1000):
        mujoco.mj_step(m, d)
    z = d.xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "ball")][2]
    top = mesh.vertices[:, 2].max()
    # rests inside, below the rim by most of the mug's height (floor a few mm up)
    assert z < 0.3 * top, z


def test_bad_arguments_raise():
    mesh = cube()
    with pytest.raises(ValueError, match="density"):
        sim_object(mesh, density=0)
    with pytest.raises(ValueError, match="friction"):
        sim_object(mesh, friction=-1)
    with pytest.raises(ValueError, match="method"):
        convex_decomposition(mesh, method="qhull")
