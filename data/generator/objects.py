"""The project's own test objects: hand-sized solids like those of the paper's Fig. 2.

Przybylski et al. grasp styrofoam toy figures (a dog, a lawn gnome, a moon, a star and a
clown), chosen for shapes that restrict where and how a hand can close. We cannot copy their
scans, so we model look-alikes as implicit solids (smooth unions of spheres, capsules,
ellipsoids, tori, cones, extruded and revolved polygons) and add three household shapes (mug,
bottle, box).

Every function here returns ``(vertices, faces)``: vertices (V, 3) float64 in metres, faces
(F, 3) int64, a closed, outward-oriented, manifold, self-intersection-free single surface,
checked before it is returned. Frame: z up, the object resting on z = 0, its bounding box
centred on the z axis (the mug: its cup's axis is the z axis, the handle points to +x);
figurines face -y, the dog +x.

``generate_all(out_dir)`` writes ``<name>.obj`` for every object (6 decimals, atomic).
Deterministic: no randomness anywhere, so the committed ``data/objects`` can be compared
against a fresh run.
"""

from __future__ import annotations

import os
import tempfile
from typing import Callable, Dict, Tuple

import numpy as np

from generator import isosurface as iso
from generator.isosurface import (
    rot,
    sd_capsule,
    sd_ellipsoid,
    sd_polygon2d,
    sd_round_box,
    sd_round_cone,
    sd_sphere,
    sd_torus,
    smin,
    union,
)

Mesh = Tuple[np.ndarray, np.ndarray]

#: Grid spacing of the marching tetrahedra (m). The thinnest designed part (the mug wall,
#: 4.5 mm) spans two or more grid steps; remeshing then puts vertices on the exact surface.
GRID = 0.002
#: Remeshing: edges as long as a chordal error of TOLERANCE allows, between MIN_EDGE and
#: MAX_EDGE, made longer everywhere if that would give more than MAX_TRIANGLES.
TOLERANCE = 0.00008
MIN_EDGE = 0.001
MAX_EDGE = 0.005
MAX_TRIANGLES = 25000

#: Bounding-box size (x, y, z) in metres, as designed (to the millimetre); meshes match to ~1 mm.
SIZES: Dict[str, Tuple[float, float, float]] = {}
#: Genus of each surface (handles): 0 for all but the mug (its handle makes a torus).
GENUS: Dict[str, int] = {}
#: One line each, for data/README.md and the generator's listing.
DESCRIPTIONS: Dict[str, str] = {}


def _polish(f, lo, hi, genus: int, name: str) -> Mesh:
    V, F = iso.marching_tetrahedra(f, lo, hi, GRID)
    V, F = iso.remesh(f, V, F, TOLERANCE, MIN_EDGE, MAX_EDGE, MAX_TRIANGLES)
    rep = iso.topology_report(V, F)
    expect = dict(boundary_edges=0, nonmanifold_edges=0, misoriented_edges=0, duplicate_faces=0,
                  singular_vertices=0, components=1, euler=2 - 2 * genus)
    bad = {k: (rep[k], v) for k, v in expect.items() if rep[k] != v}
    if bad or rep["volume"] <= 0:
        raise RuntimeError(f"{name}: generated mesh is not a closed genus-{genus} surface: {bad} (got, wanted), "
                           f"volume {rep['volume']}")
    hits = iso.self_intersections(V, F)
    if hits:
        raise RuntimeError(f"{name}: generated mesh intersects itself ({hits} edge-face crossings)")
    return V.astype(np.float64), F.astype(np.int64)


def _register(name, size, genus, description):
    def deco(fn):
        SIZES[name] = size
        GENUS[name] = genus
        DESCRIPTIONS[name] = description
        fn.__doc__ = f"{description} Returns (vertices (V, 3) m, faces (F, 3))."
        return fn
    return deco


# ---------------------------------------------------------------------------------------------
# 2D outlines with rounded corners (for extrusions and revolutions).


def _fillet(poly, radii, seg_per_rad=6.0):
    """Replace each corner i of a closed polygon by a circular arc of radius radii[i] tangent to
    both edges (convex or concave corners alike); radius 0 keeps the corner."""
    poly = np.asarray(poly, float)
    n = len(poly)
    out = []
    for i in range(n):
        P, A, B = poly[i], poly[i - 1], poly[(i + 1) % n]
        r = radii[i]
        if r <= 0:
            out.append(P)
            continue
        u1 = (A - P) / np.linalg.norm(A - P)
        u2 = (B - P) / np.linalg.norm(B - P)
        half = 0.5 * np.arccos(np.clip(u1 @ u2, -1.0, 1.0))
        t = r / np.tan(half)
        if t > 0.5 * min(np.linalg.norm(A - P), np.linalg.norm(B - P)) + 1e-12:
            raise ValueError(f"fillet radius {r} too large at corner {i}")
        bis = u1 + u2
        C = P + bis / np.linalg.norm(bis) * (r / np.sin(half))
        T1, T2 = P + u1 * t, P + u2 * t
        a1 = np.arctan2(*(T1 - C)[::-1])
        a2 = np.arctan2(*(T2 - C)[::-1])
        da = (a2 - a1 + np.pi) % (2 * np.pi) - np.pi  # the short way round
        k = max(2, int(np.ceil(abs(da) * seg_per_rad)))
        for s in np.linspace(0.0, 1.0, k + 1):
            a = a1 + s * da
            out.append(C + r * np.array([np.cos(a), np.sin(a)]))
    return np.array(out)


def _mirror_profile(half):
    """Closed (rho, z) outline symmetric about rho = 0 from its rho >= 0 half (listed from the
    axis at the bottom, up the outside, back to the axis at the top): revolving it gives an
    exact signed distance via rho = |(x, y)|."""
    half = np.asarray(half, float)
    left = half[::-1].copy()
    left[:, 0] *= -1
    full = np.concatenate([half, left])
    keep = np.ones(len(full), bool)
    keep[np.isclose(full[:, 0], 0.0)] = False  # points on the axis are interior to straight runs
    return full[keep]


#: Raster step for 2D outlines (m): interpolation error ~ step^2 / (8 * corner radius) < 4 um.
RASTER = 0.0003


def _outline_sdf(poly):
    """Fast signed distance to a closed outline (M, 2): exact values on a raster, interpolated."""
    lo, hi = poly.min(0) - 0.004, poly.max(0) + 0.004
    return iso.Raster2D(lambda q: sd_polygon2d(q, poly), lo, hi, RASTER)


def _revolved(profile):
    half = _outline_sdf(profile)

    def f(p):
        return half(np.stack([np.hypot(p[:, 0], p[:, 1]), p[:, 2]], axis=1))
    return f


# ---------------------------------------------------------------------------------------------
# The paper's figures, as look-alikes.


@_register("moon", (0.080, 0.101, 0.023), 0,
           "Crescent moon lying flat: a thick tapered arc opening towards +x, 10 cm tall (y), 8 cm wide, "
           "2.3 cm thick in the middle, rounded tips.")
def crescent_moon() -> Mesh:
    Rc, phi_max = 0.040, 2.1
    w_tip, w_mid = 0.004, 0.016
    z0 = 0.6 * w_mid + 0.002  # half-thickness at the middle, the height of the mid-plane

    def widths(s):
        w = w_tip + (w_mid - w_tip) * np.cos(0.5 * np.pi * s) ** 0.7
        return w, 0.6 * w + 0.002

    def f(p):
        q = p - np.array([0.0, 0.0, z0])
        phi = np.arctan2(q[:, 1], -q[:, 0])  # 0 at the thick middle (towards -x)
        s = np.clip(phi / phi_max, -1.0, 1.0)
        pc = s * phi_max
        u = np.stack([-np.cos(pc), np.sin(pc)], 1)  # radial direction of the arc point
        t = np.stack([np.sin(pc), np.cos(pc)], 1)
        d = q[:, :2] - Rc * u
        du, dt = (d * u).sum(1), (d * t).sum(1)
        w, h = widths(np.abs(s))
        k0 = np.sqrt((du / w) ** 2 + (dt / w) ** 2 + (q[:, 2] / h) ** 2)
        return (k0 - 1.0) * np.minimum(w, h)

    # Centre the bounding box on the z axis.
    V, F = _polish(f, [-0.06, -0.055, -0.005], [0.03, 0.055, 0.03], 0, "moon")
    return _recentre(V), F


def _recentre(V):
    c = 0.5 * (V.min(0) + V.max(0))
    V = V.copy()
    V[:, 0] -= c[0]
    V[:, 1] -= c[1]
    return V


def _star_outline(r_tip=0.05, ratio=0.5, tip_round=0.003, notch_round=0.004):
    ang = np.pi / 2 + np.arange(10) * np.pi / 5
    rad = np.where(np.arange(10) % 2 == 0, 1.0, ratio)
    poly = np.stack([rad * np.cos(ang), rad * np.sin(ang)], 1)
    # Fillet at unit size, then scale so the rounded tips reach r_tip exactly.
    radii = np.where(np.arange(10) % 2 == 0, tip_round, notch_round) / r_tip
    out = _fillet(poly, radii, seg_per_rad=8.0)
    return out * (r_tip / np.linalg.norm(out, axis=1).max())


@_register("star", (0.095, 0.091, 0.025), 0,
           "Five-pointed star lying flat: tips on a 10 cm circle, 2.5 cm thick, rounded tips, notches and edges.")
def star() -> Mesh:
    outline = _outline_sdf(_star_outline())
    half_t, edge_r = 0.0125, 0.005

    def f(p):
        d2 = outline(p[:, :2])
        # Extrusion with edges rounded by edge_r.
        w = np.stack([d2 + edge_r, np.abs(p[:, 2] - half_t) - (half_t - edge_r)], 1)
        return np.linalg.norm(np.maximum(w, 0.0), axis=1) + np.minimum(w.max(1), 0.0) - edge_r

    V, F = _polish(f, [-0.052, -0.045, -0.003], [0.052, 0.053, 0.028], 0, "star")
    return _recentre(V), F


@_register("clown", (0.124, 0.056, 0.140), 0,
           "Clown figurine 14 cm tall: big shoes, short legs, round body with a ruff collar, arms out, "
           "head with nose, cone hat with a pompom.")
def clown() -> Mesh:
    def f(p):
        body = union([
            sd_ellipsoid(p, [0, 0, 0.058], [0.030, 0.024, 0.030]),       # torso
            sd_torus(p, [0, 0, 0.087], 0.016, 0.0065),                  # ruff collar
            sd_sphere(p, [0, 0, 0.1035], 0.0185),                       # head
        ], 0.004)
        face = smin(body, sd_sphere(p, [0, -0.019, 0.102], 0.005), 0.002)  # nose
        hat = smin(sd_round_cone(p, [0, 0.001, 0.1195], [0, 0.001, 0.1335], 0.0095, 0.0025),
                   sd_sphere(p, [0, 0.001, 0.1355], 0.0045), 0.002)
        limbs = []
        for sx in (-1.0, 1.0):
            limbs += [
                sd_ellipsoid(p, [sx * 0.018, -0.006, 0.010], [0.0135, 0.026, 0.010]),  # shoe
                sd_capsule(p, [sx * 0.018, 0.0, 0.016], [sx * 0.016, 0.0, 0.040], 0.0085),  # leg
                sd_capsule(p, [sx * 0.020, 0.0, 0.078], [sx * 0.050, -0.006, 0.056], 0.0068),  # arm
                sd_sphere(p, [sx * 0.0525, -0.007, 0.053], 0.0095),       # hand
            ]
        return union([smin(face, hat, 0.003)] + limbs, 0.004)

    V, F = _polish(f, [-0.07, -0.04, -0.005], [0.07, 0.035, 0.145], 0, "clown")
    return _recentre(V), F


@_register("gnome", (0.107, 0.075, 0.180), 0,
           "Lawn gnome 18 cm tall: boots, stout body with arms, round head, nose, pointed beard, "
           "tall bent pointed hat.")
def gnome() -> Mesh:
    def f(p):
        parts = [
            sd_ellipsoid(p, [0, 0, 0.056], [0.038, 0.034, 0.046]),        # body
            sd_sphere(p, [0, -0.004, 0.106], 0.023),                      # head
            sd_round_cone(p, [0, -0.018, 0.098], [0, -0.036, 0.058], 0.016, 0.005),  # beard
            sd_round_cone(p, [0, 0.004, 0.124], [0, 0.008, 0.152], 0.025, 0.012),    # hat
            sd_round_cone(p, [0, 0.008, 0.152], [0, 0.019, 0.176], 0.012, 0.004),    # hat tip
        ]
        for sx in (-1.0, 1.0):
            parts += [
                sd_ellipsoid(p, [sx * 0.019, -0.010, 0.011], [0.016, 0.024, 0.011]),  # boot
                sd_capsule(p, [sx * 0.030, -0.002, 0.085], [sx * 0.043, -0.012, 0.054], 0.010),  # arm
                sd_sphere(p, [sx * 0.041, -0.016, 0.050], 0.011),          # hand
            ]
        head = smin(parts[1], sd_sphere(p, [0, -0.028, 0.107], 0.007), 0.002)  # nose
        return union([parts[0], head] + parts[2:], 0.005)

    V, F = _polish(f, [-0.065, -0.055, -0.005], [0.065, 0.05, 0.185], 0, "gnome")
    return _recentre(V), F


@_register("dog", (0.201, 0.054, 0.133), 0,
           "Standing dog 20 cm long: long body, four legs with paws, neck, head with snout, "
           "nose and floppy ears, raised tail.")
def dog() -> Mesh:
    def f(p):
        parts = [
            sd_ellipsoid(p, [0, 0, 0.066], [0.060, 0.027, 0.029]),        # body
            sd_capsule(p, [0.046, 0, 0.078], [0.066, 0, 0.105], 0.016),    # neck
            sd_sphere(p, [0.071, 0, 0.112], 0.021),                       # head
            sd_round_cone(p, [0.080, 0, 0.108], [0.100, 0, 0.101], 0.012, 0.009),  # snout
            sd_sphere(p, [0.1045, 0, 0.103], 0.005),                      # nose
            sd_round_cone(p, [-0.055, 0, 0.078], [-0.086, 0, 0.104], 0.0075, 0.0045),  # tail
        ]
        for sy in (-1.0, 1.0):
            parts.append(sd_ellipsoid(p, [0.066, sy * 0.019, 0.112], [0.010, 0.0045, 0.016],
                                      rot([1, 0, 0], sy * 0.35)))       # ear
            for x in (-0.040, 0.040):
                parts += [
                    sd_capsule(p, [x, sy * 0.015, 0.060], [x + 0.002, sy * 0.017, 0.012], 0.0085),  # leg
                    sd_ellipsoid(p, [x + 0.006, sy * 0.017, 0.008], [0.013, 0.010, 0.008]),  # paw
                ]
        return union(parts, 0.004)

    V, F = _polish(f, [-0.105, -0.045, -0.005], [0.12, 0.045, 0.14], 0, "dog")
    return _recentre(V), F


# ---------------------------------------------------------------------------------------------
# Household shapes.


@_register("mug", (0.1205, 0.080, 0.095), 1,
           "Mug: 8 cm wide, 9.5 cm tall, 4.5 mm wall, 7 mm bottom, rounded lip, ring handle on +x "
           "(genus 1).")
def mug() -> Mesh:
    Ro, Ri, H, tb = 0.040, 0.0355, 0.095, 0.007
    half = [(0.0, 0.0), (Ro, 0.0), (Ro, H), (Ri, H), (Ri, tb), (0.0, tb)]
    full = _mirror_profile(half)
    # Corners of `full` in order: (Ro,0) (Ro,H) (Ri,H) (Ri,tb) (-Ri,tb) (-Ri,H) (-Ro,H) (-Ro,0).
    profile = _fillet(full, [0.004, 0.002, 0.002, 0.004, 0.004, 0.002, 0.002, 0.004])
    cup = _revolved(profile)
    Ry = rot([1, 0, 0], np.pi / 2)  # torus axis along y: the ring lies in the xz plane

    def f(p):
        ring = sd_torus(p, [Ro + 0.011, 0.0, 0.050], 0.023, 0.0065, Ry)
        handle = np.maximum(ring, (Ro - 0.002) - p[:, 0])  # cut where it would enter the cup
        return smin(cup(p), handle, 0.003)

    return _polish(f, [-0.045, -0.045, -0.005], [0.085, 0.045, 0.1], 1, "mug")


@_register("bottle", (0.066, 0.066, 0.200), 0,
           "Bottle 20 cm tall: 6.6 cm body, curved shoulder, 2.5 cm neck, lip ring (solid).")
def bottle() -> Mesh:
    R, rn, rl = 0.033, 0.0125, 0.015
    z_body, z_neck = 0.115, 0.165
    s = np.linspace(0.0, 1.0, 14)[1:-1]
    shoulder = [(rn + (R - rn) * 0.5 * (1 + np.cos(np.pi * t)), z_body + (z_neck - z_body) * t) for t in s]
    half = ([(0.0, 0.0), (R, 0.0), (R, z_body)] + shoulder +
            [(rn, z_neck), (rn, 0.186), (rl, 0.188), (rl, 0.196), (0.0135, 0.200), (0.0, 0.200)])
    full = _mirror_profile(half)
    n = len(full)
    radii = np.zeros(n)
    # Round the bottom edge, the lip ring and the top edge (both mirror halves).
    for i, pt in enumerate(full):
        r, z = abs(pt[0]), pt[1]
        if np.isclose(z, 0.0):
            radii[i] = 0.005
        elif np.isclose(z, 0.186) or np.isclose(z, 0.188) or np.isclose(z, 0.196):
            radii[i] = 0.001
        elif np.isclose(z, 0.200):
            radii[i] = 0.0015
    profile = _fillet(full, radii)
    return _polish(_revolved(profile), [-0.036, -0.036, -0.005], [0.036, 0.036, 0.205], 0, "bottle")


@_register("box", (0.100, 0.060, 0.040), 0, "Box 10 x 6 x 4 cm with edges rounded to 3 mm.")
def box() -> Mesh:
    def f(p):
        return sd_round_box(p, [0, 0, 0.020], [0.050, 0.030, 0.020], 0.003)

    return _polish(f, [-0.052, -0.032, -0.002], [0.052, 0.032, 0.042], 0, "box")


OBJECTS: Dict[str, Callable[[], Mesh]] = {
    "moon": crescent_moon,
    "star": star,
    "clown": clown,
    "gnome": gnome,
    "dog": dog,
    "mug": mug,
    "bottle": bottle,
    "box": box,
}


# ---------------------------------------------------------------------------------------------
# Output.


def obj_text(vertices: np.ndarray, faces: np.ndarray, comment: str = "") -> str:
    """Wavefront OBJ text: vertices with 6 decimals (micrometres), 1-based faces."""
    lines = [f"# {c}" for c in comment.splitlines()] if comment else []
    lines += ["v %.6f %.6f %.6f" % tuple(v) for v in np.asarray(vertices, float).tolist()]
    lines += ["f %d %d %d" % tuple(t) for t in (np.asarray(faces, np.int64) + 1).tolist()]
    return "\n".join(lines) + "\n"


def write_obj(path: str, vertices: np.ndarray, faces: np.ndarray, comment: str = "") -> None:
    """Write an OBJ atomically: to a temporary file in the same folder, then os.replace."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".obj", dir=folder)
    try:
        with os.fdopen(fd, "w", newline="\n") as fh:
            fh.write(obj_text(vertices, faces, comment))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; a data file is not
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_obj(path: str) -> Mesh:
    """Read back what write_obj wrote (v and triangular f lines only)."""
    vs, fs = [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("v "):
                vs.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                fs.append([int(x.split("/")[0]) - 1 for x in line.split()[1:4]])
    return np.array(vs, np.float64).reshape(-1, 3), np.array(fs, np.int64).reshape(-1, 3)


def generate_all(out_dir: str, names=None) -> Dict[str, str]:
    """Generate the objects (all, or those named) and write ``out_dir/<name>.obj``.
    Returns name -> path."""
    os.makedirs(out_dir, exist_ok=True)
    paths = {}
    for name in names or OBJECTS:
        V, F = OBJECTS[name]()
        path = os.path.join(out_dir, f"{name}.obj")
        write_obj(path, V, F, f"matgrasp test object '{name}' (metres, z up), generated by "
                              f"matgrasp.objects; do not edit.\n{DESCRIPTIONS[name]}")
        paths[name] = path
    return paths


__all__ = ["OBJECTS", "SIZES", "GENUS", "DESCRIPTIONS", "generate_all", "write_obj", "read_obj",
           "obj_text", "crescent_moon", "star", "clown", "gnome", "dog", "mug", "bottle", "box"]
