"""Regenerate the shipped convex decompositions of the bundled objects (a development tool).

    PYTHONPATH=python .venv/bin/python data/decompositions/generate_decompositions.py

One NAME-HASH-coacd.npz per object in data/objects (HASH = matgrasp.mesh_hash of the loaded
mesh, so a change of the mesh or of its loading makes a new file; delete the stale one). CoACD
at the threshold of matgrasp.sim.objects.METHODS; 0.4-60 s per object on 2 cores.
"""

import time

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim.objects import convex_decomposition, save_parts, shipped_dir

if __name__ == "__main__":
    for name, path in bundled_objects().items():
        mesh = matgrasp.load_mesh(path)
        t = time.perf_counter()
        d = convex_decomposition(mesh, method="coacd", use_cache=False)
        save_parts(shipped_dir() / f"{name}-{d.mesh_hash}-coacd.npz", d.parts)
        print(f"{name}: {len(d)} parts, {time.perf_counter() - t:.1f} s")
