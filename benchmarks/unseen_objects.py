"""The object sets the unseen-objects benchmarks draw from, split once into a development set
(looked at while changing code) and a test set (reported, never tuned on).

Sources, none needing a network at run time:
- ``random``: pybullet's ``pybullet_data/random_urdfs`` (1,000 procedurally generated objects,
  zlib licence; their URDFs scale the OBJ files by 0.015, to 6-12 cm). A benchmark
  dependency only: ``pip install pybullet`` (the ``bench`` extra). Dev 000-499, test 500-999.
- ``shared``: the real meshes of ``../shared/meshes`` (developers and CI only), sorted by name:
  odd positions dev, even positions test. YCB scans are in metres; the others are rescaled
  to 12 cm.
- ``bundled``: the project's eight objects. Tuned on for years: reported apart, never as a
  held-out figure.
"""

from __future__ import annotations

import pathlib
from typing import List, NamedTuple, Optional

import numpy as np

SHARED = pathlib.Path(__file__).resolve().parents[2] / "shared" / "meshes"
YCB = ("banana", "mug", "mustard_bottle", "power_drill")  # metres at true size
#: pybullet's random objects' own scale (their URDF <mesh scale="0.015 ...">)
RANDOM_SCALE = 0.015
SPLITS = ("dev", "test")


class UnseenObject(NamedTuple):
    name: str
    source: str   # random, shared, bundled
    split: str    # dev, test
    path: str
    units: Optional[float]        # scale to metres (None: metres)
    target_size: Optional[float]  # largest extent after loading (None: as scaled)


def random_objects_dir() -> Optional[pathlib.Path]:
    """pybullet_data/random_urdfs, or None without pybullet."""
    try:
        import pybullet_data
    except ImportError:
        return None
    d = pathlib.Path(pybullet_data.getDataPath()) / "random_urdfs"
    return d if d.is_dir() else None


def objects(split: str, sources=("random", "shared"), per_source: Optional[int] = None,
            seed: int = 0) -> List[UnseenObject]:
    """The objects of ``split`` from ``sources``; with ``per_source``, that many of each source
    drawn without replacement (seeded), in a fixed order."""
    if split not in SPLITS:
        raise ValueError(f"split: expected one of {SPLITS}, got {split!r}")
    out: List[UnseenObject] = []
    rng = np.random.default_rng(seed)
    for source in sources:
        found = []
        if source == "random":
            d = random_objects_dir()
            if d is None:
                continue
            numbers = range(0, 500) if split == "dev" else range(500, 1000)
            found = [UnseenObject(f"random_{i:03d}", "random", split, str(d / f"{i:03d}" / f"{i:03d}.obj"),
                                  RANDOM_SCALE, None) for i in numbers if (d / f"{i:03d}" / f"{i:03d}.obj").is_file()]
        elif source == "shared":
            if not SHARED.is_dir():
                continue
            paths = sorted(p for p in SHARED.iterdir() if p.suffix in (".obj", ".off"))
            parity = 1 if split == "dev" else 0
            found = [UnseenObject(p.stem, "shared", split, str(p), None, None if p.stem in YCB else 0.12)
                     for i, p in enumerate(paths) if i % 2 == parity]
        elif source == "bundled":
            from matgrasp.resources import bundled_objects
            if split == "dev":
                found = [UnseenObject(n, "bundled", "dev", str(p), None, None) for n, p in bundled_objects().items()]
        else:
            raise ValueError(f"sources: unknown {source!r}; known: random, shared, bundled")
        if per_source is not None and len(found) > per_source:
            found = [found[i] for i in sorted(rng.choice(len(found), size=per_source, replace=False))]
        out += found
    return out


def wilson(k: int, n: int, z: float = 1.96):
    """The Wilson score interval (low, high) of k successes in n trials (95 % for z = 1.96)."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)
