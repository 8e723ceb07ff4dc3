"""Perception benchmark: identification and 6D pose of the bundled objects from rendered
stereo frames of ARMAR-IIIb's head cameras, the eigenspace method (matgrasp.perception) side
by side with a classical 3D baseline (PPF + ICP on the SGBM point cloud) on the same frames.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_perception.py \
        [--placements 200] [--multi 100] [--baseline-placements 10] [--output benchmarks/figures]

Frames come from the MuJoCo scene of tests/python/perception/perception_frames.py (table, single-
coloured objects resting upright at random positions 0.5-0.8 m in front of the robot and
random yaw, colours drawn at random so that colour carries no identity). Prints markdown
tables; writes the figure perception_errors.png to --output and, with --json, every frame's
numbers. Results and how they were made: benchmarks/README_perception.md.
"""

from __future__ import annotations

import os

# OpenBLAS's threads spin against other jobs on a shared machine and made small LAPACK calls
# 50x slower here; the method itself is single-threaded.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MUJOCO_GL", "egl")

import argparse  # noqa: E402
import json  # noqa: E402
import pathlib  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python" / "perception"))

import perception_frames as pf  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.perception import ObjectDatabase  # noqa: E402
from matgrasp.perception import metrics as M  # noqa: E402
from matgrasp.perception import ppf_baseline as B  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402


def load_meshes():
    out = {}
    for name, path in bundled_objects().items():
        m = matgrasp.load_mesh(path)
        out[name] = (np.asarray(m.vertices, dtype=float), np.asarray(m.faces))
    return out


def errors(db, name, pose_est, pose_gt):
    obj = db.object(name)
    sil = obj.silhouette
    pts = sil.coarse().vertices
    return dict(rot_deg=float(np.degrees(obj.symmetry.rotation_error(pose_est[:3, :3], pose_gt[:3, :3]))),
                trans_mm=1000 * M.centroid_error(pose_est, pose_gt, sil.centroid),
                add_s=M.add_s(pose_est, pose_gt, pts), mssd=M.mssd(pose_est, pose_gt, pts, obj.symmetry),
                diameter=sil.diameter)


def match_detection(dets, name, pose_gt, centroid, max_dist=0.05):
    """The detection of `name` nearest to the true centroid, within max_dist, else None."""
    c = pose_gt[:3, :3] @ centroid + pose_gt[:3, 3]
    best = None
    for d in dets:
        if d.name != name:
            continue
        e = np.linalg.norm(d.pose[:3, :3] @ centroid + d.pose[:3, 3] - c)
        if e < max_dist and (best is None or e < best[0]):
            best = (e, d)
    return None if best is None else best[1]


def visible_fraction(renderer, db, placements, k):
    """Fraction of object k's silhouette in the left image not hidden by the others."""
    from matgrasp.perception.segmentation import segment

    name, pose, _ = placements[k]
    cam = renderer.stereo.left
    full = db.object(name).silhouette.render(np.linalg.inv(cam.pose) @ pose, cam.K, (cam.height, cam.width)) > 0
    alone, _ = renderer.render([placements[k]])
    seen, _ = renderer.render(placements)
    mask_alone = np.zeros(full.shape, bool)
    for r in segment(alone):
        mask_alone |= r.mask > 0
    same = np.all(seen == alone, axis=2)
    return float(np.count_nonzero(mask_alone & same) / max(np.count_nonzero(full), 1))


def summarise(rows):
    ok = [r for r in rows if r["identified"]]
    if not rows:
        return {}
    out = dict(n=len(rows), id_acc=100.0 * len(ok) / len(rows))
    if ok:
        rot = np.array([r["rot_deg"] for r in ok])
        tr = np.array([r["trans_mm"] for r in ok])
        out.update(rot_med=float(np.median(rot)), rot_p95=float(np.percentile(rot, 95)),
                   tr_med=float(np.median(tr)), tr_p95=float(np.percentile(tr, 95)))
    # recalls count every placement; a missed or misidentified object is a miss
    out["adds_recall"] = 100.0 * np.mean([r["identified"] and r["add_s"] < 0.1 * r["diameter"] for r in rows])
    mssd_all = [r["mssd"] if r["identified"] else np.inf for r in rows]
    diam = np.array([r["diameter"] for r in rows])
    out["mssd_ar"] = 100.0 * float(np.mean([np.mean(np.array(mssd_all) < t * diam) for t in M.MSSD_THRESHOLDS]))
    ms = [r["ms"] for r in rows if "ms" in r]
    if ms:
        out["ms_med"] = float(np.median(ms))
        out["ms_p95"] = float(np.percentile(ms, 95))
    cpu = [r["cpu_ms"] for r in rows if "cpu_ms" in r]
    if cpu:
        out["cpu_med"] = float(np.median(cpu))
    return out


def table(title, groups):
    print(f"\n### {title}\n")
    print("| set | n | id % | trans med / p95 mm | rot med / p95 deg | ADD-S@0.1d % | MSSD AR % | wall ms med / p95 | CPU ms med |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, s in groups.items():
        if not s:
            continue
        f = lambda k, fmt="{:.2f}": fmt.format(s[k]) if k in s else "-"  # noqa: E731
        print(f"| {name} | {s['n']} | {s['id_acc']:.1f} | {f('tr_med')} / {f('tr_p95')} | "
              f"{f('rot_med')} / {f('rot_p95')} | {s['adds_recall']:.1f} | {s['mssd_ar']:.1f} | "
              f"{f('ms_med', '{:.0f}')} / {f('ms_p95', '{:.0f}')} | {f('cpu_med', '{:.0f}')} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--placements", type=int, default=200, help="single-object frames per object")
    ap.add_argument("--multi", type=int, default=100, help="frames with 2-3 objects")
    ap.add_argument("--baseline-placements", type=int, default=10,
                    help="single-object frames per object also given to the PPF baseline")
    ap.add_argument("--output", default=str(ROOT / "benchmarks" / "figures"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--upright", action="store_true",
                    help="occlusion frames: tell recognize that the objects stand as modelled (z up), as execution "
                         "does with the resting poses' up axes")
    ap.add_argument("--recognize", nargs="*", default=[], metavar="KEY=VALUE",
                    help="occlusion frames: more recognize options (numbers), e.g. occluded_candidates=8")
    ap.add_argument("--upright-yaws", type=int, default=None,
                    help="recognize's occluded_upright_yaws (default: its own; 0: no upright hypotheses)")
    ap.add_argument("--json", default="", help="also write every frame's numbers to this JSON file")
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args(argv)
    if args.quick:
        args.placements, args.multi, args.baseline_placements = 1, 1, 0
    out_dir = pathlib.Path(args.output)
    out_dir.mkdir(parents=True, exist_ok=True)

    meshes = load_meshes()
    t = time.perf_counter()
    db = ObjectDatabase.train(meshes, seed=args.seed)
    train_s = time.perf_counter() - t
    print(f"trained {len(meshes)} objects, {len(db.labels)} views, in {train_s:.1f} s")
    renderer = pf.FrameRenderer(meshes, copies=1)
    stereo = renderer.stereo
    baseline = None
    if args.baseline_placements > 0:
        t = time.perf_counter()
        baseline = B.PPFBaseline(meshes, seed=args.seed)
        print(f"PPF baseline trained in {time.perf_counter() - t:.1f} s")

    rows, base_rows, pair_ms, pair_cpu_ms = [], [], [], []
    for oi, name in enumerate(meshes):
        rng = np.random.default_rng([args.seed, oi])
        for k in range(args.placements):
            pl = pf.random_scene(rng, meshes, [name])
            left, right = renderer.render(pl)
            t, c = time.perf_counter(), time.process_time()
            dets = db.recognize(left, right, stereo)
            pair_ms.append(1000 * (time.perf_counter() - t))
            pair_cpu_ms.append(1000 * (time.process_time() - c))
            gt = pl[0][1]
            d = match_detection(dets, name, gt, db.object(name).silhouette.centroid)
            row = dict(object=name, identified=d is not None, diameter=db.object(name).silhouette.diameter,
                       detections=len(dets), wrong=[x.name for x in dets if x.name != name])
            if d is not None:
                row.update(errors(db, name, d.pose, gt), ms=1000 * d.seconds, cpu_ms=1000 * d.cpu_seconds)
            rows.append(row)
            if baseline is not None and k < args.baseline_placements:
                t = time.perf_counter()
                cloud = B.stereo_point_cloud(left, right, stereo)
                above, normal, _ = B.remove_plane(cloud, np.random.default_rng(k))
                clusters = B.clusters_over_plane(above, normal)
                brow = dict(object=name, identified=False, diameter=row["diameter"])
                if clusters:
                    bd = baseline.detect(clusters[0], stereo.left.pose[:3, 3])
                    brow["identified"] = bd.name == name
                    brow["guess"] = bd.name
                    if bd.name == name:
                        brow.update(errors(db, name, bd.pose, gt))
                brow["ms"] = 1000 * (time.perf_counter() - t)
                base_rows.append(brow)
                # the same frames for the eigenspace method, for a like-for-like comparison
                rows[-1]["baseline_frame"] = True
        print(f"{name}: {sum(r['identified'] for r in rows if r['object'] == name)}/{args.placements} identified",
              flush=True)

    multi_rows, multi_ms = [], []
    wrong_names = 0
    # --upright: the objects stand as modelled (z up), the prior execution gives from the resting poses
    recognize_options = {"upright": {n: (0.0, 0.0, 1.0) for n in meshes}} if args.upright else {}
    if args.upright_yaws is not None:
        recognize_options["occluded_upright_yaws"] = args.upright_yaws
    for kv in args.recognize:
        k, v = kv.split("=", 1)
        recognize_options[k] = float(v) if "." in v else int(v)
    rng = np.random.default_rng([args.seed, 99])
    names = list(meshes)
    for k in range(args.multi):
        n = int(rng.integers(2, 4))
        chosen = [names[i] for i in rng.choice(len(names), n, replace=False)]
        # each further object behind the previous one as the left eye sees it, shifted
        # sideways: partial occlusion
        pl = pf.occluding_scene(rng, meshes, chosen, stereo.left.pose[:3, 3])
        left, right = renderer.render(pl)
        t = time.perf_counter()
        dets = db.recognize(left, right, stereo, **recognize_options)
        multi_ms.append(1000 * (time.perf_counter() - t))
        # a named detection with no object of that name within 5 cm of it: a wrong object
        wrong_names += sum(1 for d in dets if d.name != "unknown" and not any(
            n == d.name and match_detection([d], n, g, db.object(n).silhouette.centroid) is not None
            for n, g, _ in pl))
        for j, (name, gt, _) in enumerate(pl):
            vis = visible_fraction(renderer, db, pl, j)
            d = match_detection(dets, name, gt, db.object(name).silhouette.centroid)
            row = dict(object=name, identified=d is not None, visible=vis, diameter=db.object(name).silhouette.diameter)
            if d is not None:
                row.update(errors(db, name, d.pose, gt), ms=1000 * d.seconds, cpu_ms=1000 * d.cpu_seconds)
            multi_rows.append(row)

    per_object = {n: summarise([r for r in rows if r["object"] == n]) for n in meshes}
    if rows:
        table("Single object per frame, eigenspace method (per object)", {**per_object, "all": summarise(rows)})
    same = [r for r in rows if r.get("baseline_frame")]
    if base_rows:
        table("Same frames: eigenspace method vs PPF + ICP baseline",
              {"eigenspace": summarise(same), "PPF + ICP": summarise(base_rows)})
    if multi_rows:
        bins = {"visible >= 90 %": [r for r in multi_rows if r["visible"] >= 0.9],
                "visible 70-90 %": [r for r in multi_rows if 0.7 <= r["visible"] < 0.9],
                "visible < 70 %": [r for r in multi_rows if r["visible"] < 0.7],
                "all": multi_rows}
        table("Two or three objects per frame, by visible fraction of the silhouette", {k: summarise(v) for k, v in bins.items()})
        print(f"\nwrong objects (a name with no such object within 5 cm) in the occlusion frames: {wrong_names}")
    med = lambda v: float(np.median(v)) if v else float("nan")  # noqa: E731
    print(f"\nms per stereo pair (segmentation + all objects), single-object frames: wall median "
          f"{med(pair_ms):.0f}, CPU median {med(pair_cpu_ms):.0f}; multi-object frames: wall median "
          f"{med(multi_ms):.0f}; training {train_s:.1f} s")
    result = dict(rows=rows, baseline=base_rows, multi=multi_rows, pair_ms=pair_ms, pair_cpu_ms=pair_cpu_ms,
                  multi_ms=multi_ms,
                  train_s=train_s, args=vars(args))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, default=float))
    if rows:
        figure(rows, base_rows, out_dir / "perception_errors.png")


def figure(rows, base_rows, path):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 3.6))
    ax1, ax2 = fig.subplots(1, 2)
    for data, label in ((rows, "eigenspace"), (base_rows, "PPF + ICP")):
        ok = [r for r in data if r["identified"]]
        if not ok:
            continue
        for ax, key in ((ax1, "trans_mm"), (ax2, "rot_deg")):
            v = np.sort([r[key] for r in ok])
            ax.plot(v, np.arange(1, len(v) + 1) / len(data), label=f"{label} (n={len(data)})")
    ax1.set_xscale("log")
    ax2.set_xscale("log")
    ax1.set_xlabel("centroid error (mm)")
    ax2.set_xlabel("rotation error, modulo symmetry (deg)")
    for ax in (ax1, ax2):
        ax.set_ylabel("fraction of frames")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right")
    fig.suptitle("Pose error, cumulative (bundled objects, rendered ARMAR-IIIb head cameras)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
