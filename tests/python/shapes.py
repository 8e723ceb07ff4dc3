"""Analytic test solids as closed, outward triangle meshes, with their exact medial axes.

Each builder returns (vertices (V, 3), faces (F, 3)). Tessellations are fine enough that the
sagitta (tessellation error) stays far below the tolerances the tests assert.
"""

import numpy as np


def _grid_surface(fn, nu, nv, wrap_u=True, cap_v=False):
    """Surface of revolution-like grid: fn(u, v) -> point, u periodic, v either periodic or
    from pole to pole (cap_v=True: v=0 and v=1 are single points)."""
    us = np.linspace(0, 1, nu, endpoint=False)
    if cap_v:
        vs = np.linspace(0, 1, nv + 1)[1:-1]
    else:
        vs = np.linspace(0, 1, nv, endpoint=False)
    V = [fn(u, v) for v in vs for u in us]
    F = []
    rows = len(vs)
    idx = lambda i, j: j * nu + (i % nu)
    for j in range(rows - 1 if cap_v else rows):
        jn = j + 1 if cap_v else (j + 1) % rows
        for i in range(nu):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, jn), idx(i, jn)
            F += [[a, b, c], [a, c, d]]
    if cap_v:
        s = len(V); V.append(fn(0, 0.0))
        t = len(V); V.append(fn(0, 1.0))
        for i in range(nu):
            F.append([s, idx(i + 1, 0), idx(i, 0)])
            F.append([t, idx(i, rows - 1), idx(i + 1, rows - 1)])
    V = np.array(V, float)
    F = np.array(F, np.int64)
    return orient_outward(V, F)


def orient_outward(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    vol = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
    return (V, F) if vol > 0 else (V, F[:, ::-1].copy())


def sphere(R=1.0, n=256):
    def fn(u, v):
        th, ph = np.pi * v, 2 * np.pi * u
        return [R * np.sin(th) * np.cos(ph), R * np.sin(th) * np.sin(ph), R * np.cos(th)]
    return _grid_surface(fn, 2 * n, n, cap_v=True)


def torus(R=1.0, r=0.3, nu=400, nv=120):
    def fn(u, v):
        a, b = 2 * np.pi * u, 2 * np.pi * v
        return [(R + r * np.cos(b)) * np.cos(a), (R + r * np.cos(b)) * np.sin(a), r * np.sin(b)]
    return _grid_surface(fn, nu, nv)


def capsule(rho=0.3, half=1.0, nu=240, nv=200):
    """Axis along z, segment |z| <= half, radius rho."""
    # Arc-length parametrisation of the profile: hemisphere, straight part, hemisphere.
    L = np.pi * rho + 2 * half
    def fn(u, v):
        s = v * L
        if s < np.pi * rho / 2:
            t = s / rho; r, z = rho * np.sin(t), -half - rho * np.cos(t)
        elif s < np.pi * rho / 2 + 2 * half:
            r, z = rho, -half + (s - np.pi * rho / 2)
        else:
            t = (s - np.pi * rho / 2 - 2 * half) / rho; r, z = rho * np.cos(t), half + rho * np.sin(t)
        a = 2 * np.pi * u
        return [r * np.cos(a), r * np.sin(a), z]
    return _grid_surface(fn, nu, nv, cap_v=True)


def cylinder(rho=0.3, half=1.0, nu=240, nz=40):
    """Closed cylinder along z (flat caps)."""
    a = 2 * np.pi * np.arange(nu) / nu
    zs = np.linspace(-half, half, nz + 1)
    V = [[rho * np.cos(t), rho * np.sin(t), z] for z in zs for t in a]
    F = []
    for j in range(nz):
        for i in range(nu):
            p, q = j * nu + i, j * nu + (i + 1) % nu
            F += [[p, q, q + nu], [p, q + nu, p + nu]]
    bot = len(V); V.append([0, 0, -half]); top = len(V); V.append([0, 0, half])
    for i in range(nu):
        F.append([bot, (i + 1) % nu, i])
        F.append([top, nz * nu + i, nz * nu + (i + 1) % nu])
    return orient_outward(np.array(V, float), np.array(F, np.int64))


def box(a=1.0, b=0.75, c=0.5):
    V = np.array([[x, y, z] for x in (-a, a) for y in (-b, b) for z in (-c, c)], float)
    F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]], np.int64)
    return orient_outward(V, F)


# Exact distance from interior points to the surface (the radius of the ball at x if x is
# medial), for protrusion and accuracy checks.
def sphere_depth(x, R=1.0):
    return R - np.linalg.norm(x, axis=1)


def box_depth(x, h=(1.0, 0.75, 0.5)):
    return np.min(np.asarray(h) - np.abs(x), axis=1)


def torus_depth(x, R=1.0, r=0.3):
    q = np.hypot(x[:, 0], x[:, 1]) - R
    return r - np.hypot(q, x[:, 2])


def capsule_depth(x, rho=0.3, half=1.0):
    z = np.clip(x[:, 2], -half, half)
    return rho - np.sqrt(x[:, 0] ** 2 + x[:, 1] ** 2 + (x[:, 2] - z) ** 2)


def cylinder_depth(x, rho=0.3, half=1.0):
    return np.minimum(rho - np.hypot(x[:, 0], x[:, 1]), half - np.abs(x[:, 2]))
