#!/usr/bin/env python3
"""Regenerate the project's test objects: data/objects/<name>.obj from data/generator/objects.py.

Usage (from the repository root, with matgrasp installed or PYTHONPATH=python):

    python3 data/generate_objects.py            # all objects
    python3 data/generate_objects.py mug star   # some
    python3 data/generate_objects.py --out /tmp/objs

Prints, per object: triangles, bounding-box extent (mm), volume (cm^3), seconds.
The output is deterministic; tests/python/test_objects.py checks the committed files against
a fresh run.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # data/: the generator package

from generator import objects  # noqa: E402
from generator.isosurface import volume  # noqa: E402


def main(argv=None) -> int:
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", help=f"objects to generate (default: all of {', '.join(objects.OBJECTS)})")
    ap.add_argument("--out", default=os.path.join(here, "objects"), help="output folder (default: data/objects)")
    args = ap.parse_args(argv)
    unknown = [n for n in args.names if n not in objects.OBJECTS]
    if unknown:
        ap.error(f"unknown object(s) {unknown}; known: {list(objects.OBJECTS)}")
    print(f"{'name':8s} {'triangles':>9s}  {'extent x y z (mm)':>22s}  {'volume cm3':>10s}  {'s':>5s}")
    for name in args.names or list(objects.OBJECTS):
        t = time.perf_counter()
        path = objects.generate_all(args.out, [name])[name]
        dt = time.perf_counter() - t
        V, F = objects.read_obj(path)
        ext = (V.max(0) - V.min(0)) * 1000
        vol = volume(V, F) * 1e6
        print(f"{name:8s} {len(F):9d}  {ext[0]:6.1f} {ext[1]:6.1f} {ext[2]:6.1f}  {vol:10.1f}  {dt:5.1f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
