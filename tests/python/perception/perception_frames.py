"""Test objects for the perception tests and benchmark, and the rendered tabletop scene.

The scene (cameras, table, palette, FrameRenderer, placements) lives in
matgrasp.perception.tabletop, where the perception notebook finds it in an installed package;
it is re-exported here so that the tests and benchmarks/bench_perception.py keep one name for
both. Importing this module sets MUJOCO_GL=egl (unless set) before mujoco is first imported.
"""

from __future__ import annotations

import os

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

from matgrasp.perception.tabletop import (  # noqa: E402,F401  (re-exported)
    EYE_OFFSETS, HEAD_TILT, HIP, PALETTE, TABLE_CENTER_XY, TABLE_HALF_XY, TABLE_TOP_Z, FrameRenderer,
    footprint_radius, head_stereo_camera, occluding_scene, random_scene, table_pose)


def box_mesh(lo, hi):
    """Closed, outward-oriented box (V (8,3), F (12,3)) between corners lo and hi."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = np.array([[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0],
                  [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]], dtype=float)
    f = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    return v, f


def voxel_mesh(filled: np.ndarray, cell: float):
    """Closed, outward-oriented surface (V, F) of a boolean voxel grid (the faces between
    filled and empty cells), vertices shared on the grid so that every edge has two faces."""
    occ = np.pad(np.asarray(filled, bool), 1)
    index, verts, faces = {}, [], []

    def vid(p):
        if p not in index:
            index[p] = len(verts)
            verts.append(p)
        return index[p]

    for axis in range(3):
        step = np.zeros(3, int)
        step[axis] = 1
        for sign in (1, -1):
            nb = np.roll(occ, -sign, axis=axis)
            for c in np.argwhere(occ & ~nb):
                # the face of cell c toward its neighbour c + sign * step
                base = c + (step if sign > 0 else 0)
                u, v = [np.eye(3, dtype=int)[k] for k in range(3) if k != axis]
                quad = [tuple(base), tuple(base + u), tuple(base + u + v), tuple(base + v)]
                ids = [vid(q) for q in quad]
                if (sign > 0) == (axis == 1):  # keep the normal pointing out of the cell
                    ids = ids[::-1]
                faces += [[ids[0], ids[1], ids[2]], [ids[0], ids[2], ids[3]]]
    v = (np.array(verts, float) - 1) * cell
    return v, np.array(faces)


def tripod_mesh(arms=(7, 5, 10), width: int = 2, cell: float = 0.0125):
    """A chiral test object: three square arms of different lengths (in cells of `cell`
    metres) along +x, +y and +z from a common corner. No rotation maps it onto its mirror
    image, because its arm lengths differ. Origin under the corner column, on its base."""
    g = np.zeros((arms[0], arms[1], arms[2]), bool)
    g[:, :width, :width] = True
    g[:width, :, :width] = True
    g[:width, :width, :] = True
    v, f = voxel_mesh(g, cell)
    return v - np.array([width * cell / 2, width * cell / 2, 0.0]), f


def mirrored(vertices, faces):
    """The mirror image through the plane x = 0, faces turned to stay outward."""
    v = np.asarray(vertices, dtype=float) * np.array([-1.0, 1.0, 1.0])
    return v, np.asarray(faces)[:, ::-1].copy()


def sphere_mesh(radius: float, rings: int = 12, segments: int = 24):
    """Closed, outward-oriented UV sphere about the origin."""
    v = [[0.0, 0.0, radius]]
    for i in range(1, rings):
        th = np.pi * i / rings
        for j in range(segments):
            ph = 2 * np.pi * j / segments
            v.append([radius * np.sin(th) * np.cos(ph), radius * np.sin(th) * np.sin(ph), radius * np.cos(th)])
    v.append([0.0, 0.0, -radius])
    f = []
    for j in range(segments):
        f.append([0, 1 + j, 1 + (j + 1) % segments])
    for i in range(rings - 2):
        a, b = 1 + i * segments, 1 + (i + 1) * segments
        for j in range(segments):
            j2 = (j + 1) % segments
            f += [[a + j, b + j, b + j2], [a + j, b + j2, a + j2]]
    last, base = len(v) - 1, 1 + (rings - 2) * segments
    for j in range(segments):
        f.append([base + j, last, base + (j + 1) % segments])
    return np.array(v), np.array(f)


def surface_samples_for_tests(vertices, faces, n: int = 4000, seed: int = 0):
    """(n, 3) points uniform over a mesh surface (seeded)."""
    from matgrasp.perception.symmetry import surface_samples

    return surface_samples(vertices, faces, n, np.random.default_rng(seed))
