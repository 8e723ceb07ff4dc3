"""The defects a new user met in matgrasp 0.1 (issue: "one house ... and the user-facing
defects"), one test each: every one of them failed on 0.1 and passes now."""

import os
import pathlib
import shutil
import struct
import subprocess
import sys

import numpy as np
import pytest

import matgrasp
from matgrasp.resources import bundled_objects

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared" / "meshes"


def cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "matgrasp.cli", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd)


def write_stl(path, V, F):
    """Binary STL: every triangle with its own three vertices (indices are lost, as in the format)."""
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(F)))
        for tri in V[F]:
            n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
            f.write(struct.pack("<12fH", *n, *tri.ravel(), 0))


# 1. Figures in notebooks: the figure functions must not switch matplotlib's backend.
def test_1_figures_leave_the_backend_and_pyplot_alone():
    import matplotlib
    import matplotlib.pyplot as plt
    from matgrasp.viz import medial_axis_figure
    before, figures = matplotlib.get_backend(), plt.get_fignums()
    ma = matgrasp.medial_axis(matgrasp.load_mesh(bundled_objects()["star"]), samples=2000)
    fig = medial_axis_figure(ma)
    assert matplotlib.get_backend() == before
    assert plt.get_fignums() == figures  # an explicit Figure, not one pyplot holds on to
    assert len(fig.axes) >= 5


# 2. Unit mistakes: an object far outside a hand's scale is refused, with the way out.
@pytest.mark.parametrize("scale, words", [(1000.0, "above 1 m"), (70.0, "above 1 m"), (0.001, "below 0.01 m")])
def test_2_objects_outside_the_hands_scale_are_refused(scale, words):
    mesh = matgrasp.load_mesh(bundled_objects()["box"], units=scale)
    with pytest.raises(matgrasp.MeshError, match=words) as e:
        matgrasp.plan_grasps(mesh, samples=2000, max_seeds=2)
    assert "--units" in str(e.value) and "target_size" in str(e.value)


def test_2_cli_plan_and_info_say_so(tmp_path):
    path = shutil.copy(bundled_objects()["box"], tmp_path / "box_mm.obj")
    r = cli("plan", path, "--units", "1000", "--samples", "2000")
    assert r.returncode == 3 and "--units" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "box_mm.grasps.json").exists()
    r = cli("info", path, "--units", "1000")
    assert r.returncode == 0 and "warning: " in r.stdout and "--target-size" in r.stdout


# 3. A saved grasp set records what it belongs to, and show refuses a mismatch.
def test_3_grasp_sets_record_object_hand_and_version_and_show_checks_them(tmp_path):
    box = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(box, samples=3000, max_seeds=2)
    assert gs.info["object"]["mesh_hash"] == matgrasp.mesh_hash(box)
    assert gs.info["hand"]["name"] == matgrasp.load_hand("armar3_right").name
    assert gs.info["software"]["matgrasp"] == matgrasp.__version__
    saved = gs.save(tmp_path / "box.json")
    assert matgrasp.GraspSet.load(saved).info["object"]["mesh_hash"] == matgrasp.mesh_hash(box)
    r = cli("show", bundled_objects()["mug"], "--grasps", saved, "--samples", "2000", "--output", tmp_path)
    assert r.returncode == 3 and "another object" in r.stderr
    r = cli("show", bundled_objects()["box"], "--units", "0.5", "--grasps", saved, "--samples", "2000",
            "--output", tmp_path)
    assert r.returncode == 3 and "scale" in r.stderr
    r = cli("show", bundled_objects()["box"], "--grasps", saved, "--hand", "parallel_jaw", "--samples", "2000",
            "--output", tmp_path)
    assert r.returncode == 3 and "hand" in r.stderr


# 4. A closed mesh written as STL loads closed; open meshes get a report and --allow-open.
def test_4_closed_mesh_exported_as_stl_is_closed(tmp_path):
    # Two boxes touching along an edge: the STL weld pinches that edge (4 faces on it).
    V, F = (np.asarray(a) for a in (matgrasp.load_mesh(bundled_objects()["box"]).vertices,
                                    matgrasp.load_mesh(bundled_objects()["box"]).faces))
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * 0.03
    cf = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                   [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    two = np.vstack([cube, cube + [0.03, 0.03, 0]])
    write_stl(tmp_path / "pinched.stl", two, np.vstack([cf, cf + 8]))
    m = matgrasp.load_mesh(tmp_path / "pinched.stl")
    assert m.report.closed and m.report.components == 2 and m.report.split_vertices == 2
    assert m.report.volume == pytest.approx(2 * 0.03 ** 3, rel=1e-6)  # STL stores float32
    # And a real object exported to STL loads as closed as its OBJ.
    write_stl(tmp_path / "box.stl", V, F)
    assert matgrasp.load_mesh(tmp_path / "box.stl").report.closed


@pytest.mark.skipif(not (SHARED / "power_drill.obj").exists(), reason="../shared/meshes is not present")
def test_4_ycb_drill_as_stl_is_closed(tmp_path):
    drill = matgrasp.load_mesh(SHARED / "power_drill.obj")
    write_stl(tmp_path / "drill.stl", np.asarray(drill.vertices), np.asarray(drill.faces))
    m = matgrasp.load_mesh(tmp_path / "drill.stl")
    assert m.report.closed and m.report.split_vertices + m.report.removed_degenerate_faces > 0
    assert m.report.volume == pytest.approx(drill.report.volume, rel=1e-5)  # STL stores float32


def test_4_info_reports_open_meshes_and_allow_open_exists(tmp_path):
    V, F = np.asarray(matgrasp.load_mesh(bundled_objects()["box"]).vertices), np.asarray(
        matgrasp.load_mesh(bundled_objects()["box"]).faces)
    with open(tmp_path / "open.obj", "w") as f:
        f.writelines(f"v {x} {y} {z}\n" for x, y, z in V)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F[:-5])
    r = cli("info", tmp_path / "open.obj")
    raw = matgrasp.validate_mesh((V, F[:-5]))
    assert r.returncode == 0 and "boundary / non-manifold edges" in r.stdout
    assert f"made solid                              {raw.boundary_edges} boundary edges: " in r.stdout, r.stdout
    assert "hole(s) filled" in r.stdout and "ok: a closed solid of hand size, ready to plan (after the repair" in r.stdout
    r = cli("plan", tmp_path / "open.obj", "--samples", "2000")
    assert r.returncode == 0 and f"made solid: {raw.boundary_edges} boundary edges: " in r.stdout, r.stdout + r.stderr
    # what no repair makes a solid of is refused with the reason, exit 3
    with open(tmp_path / "sheet.obj", "w") as f:
        f.write("v 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nf 1 2 3\nf 1 3 4\n")
    r = cli("plan", tmp_path / "sheet.obj", "--samples", "2000")
    assert r.returncode == 3 and "cannot be made a solid (4 boundary edges): it is a flat sheet" in r.stderr, r.stderr
    r = cli("info", tmp_path / "sheet.obj")
    assert r.returncode == 0 and "warning: planning refuses it: no solid can be made of it" in r.stdout


# 5. plan keeps its result, checks the output first, and writes ordinary files.
def test_5_plan_saves_beside_the_mesh_by_default_with_usual_permissions(tmp_path):
    path = shutil.copy(bundled_objects()["box"], tmp_path / "box.obj")
    old = os.umask(0o022)
    try:
        r = cli("plan", path, "--samples", "2000", "--max-seeds", "2", "--quiet")
    finally:
        os.umask(old)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "box.grasps.json"
    assert out.exists() and f"saved {out}" in r.stdout
    assert out.stat().st_mode & 0o777 == 0o644
    assert len(matgrasp.GraspSet.load(out)) > 0


def test_5_bad_output_is_refused_before_planning(tmp_path):
    (tmp_path / "a_file").write_text("in the way")
    r = cli("plan", bundled_objects()["box"], "-o", tmp_path / "a_file" / "g.json")
    assert r.returncode == 3 and "a_file" in r.stderr
    assert "medial axis" not in r.stdout  # refused before any work
    r = cli("plan", bundled_objects()["box"], "-o", tmp_path / "g.txt")
    assert r.returncode == 3 and ".json or .npz" in r.stderr and ".graspset-" not in r.stderr


# 6. --version, --verbose anywhere, --help with every default and the bundled hands.
def test_6_version_verbose_and_help():
    r = cli("--version")
    assert r.returncode == 0 and matgrasp.__version__ in r.stdout
    r = cli("info", "/no/such.obj", "--verbose")
    assert r.returncode != 0 and "Traceback" in r.stderr
    r = cli("plan", "--help")
    assert r.returncode == 0
    for words in ("default: 0.01", "default: 64", "default: 20000", "armar3_right", "parallel_jaw"):
        assert words in r.stdout, words


# 7. "candidates" means all of them; the tried ones are counted apart.
def test_7_table_counts_all_candidates_and_the_tried_ones(tmp_path):
    r = cli("plan", bundled_objects()["box"], "--samples", "3000", "--max-seeds", "3", "-o", tmp_path / "b.json")
    assert r.returncode == 0, r.stderr
    header, row = r.stdout.splitlines()[-4:-2]
    assert "candidates" in header and "tried" in header
    gs = matgrasp.GraspSet.load(tmp_path / "b.json")
    cols = row.split()
    assert int(cols[2].replace(",", "")) == gs.info["counts"]["candidates_all"] > int(cols[3]) == len(gs)
    assert "max-seeds" in r.stdout or "max_seeds" in cli("plan", "--help").stdout


# 8. Error wording.
def test_8_error_messages_say_what_is_wrong(tmp_path):
    (tmp_path / "nan.obj").write_text("v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n")
    with pytest.raises(matgrasp.MeshError, match="line 3: vertex coordinate 'nan' is not finite"):
        matgrasp.load_mesh(tmp_path / "nan.obj")
    (tmp_path / "range.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 5\n")
    with pytest.raises(matgrasp.MeshError, match="line 6: face refers to vertex 5, but the file has 4 vertices"):
        matgrasp.load_mesh(tmp_path / "range.obj")
    with pytest.raises(matgrasp.MeshError, match="is a folder"):
        matgrasp.load_mesh(tmp_path)


# 9. Figures: the object drawn, any grasp, and an interactive view.
def test_9_show_draws_any_grasp_and_the_candidates_over_the_object(tmp_path):
    from matgrasp.viz import candidates_figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(mesh, samples=3000, max_seeds=4)
    saved = gs.save(tmp_path / "box.json")
    worst = int(np.argmin(gs.epsilon))  # not among the best three
    r = cli("show", bundled_objects()["box"], "--grasps", saved, "--grasp", worst, "--samples", "3000",
            "--output", tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "box_grasps.png").stat().st_size > 10_000
    ma = matgrasp.medial_axis(mesh, samples=3000)
    sym = matgrasp.local_symmetry(ma)
    fig = candidates_figure(ma, sym, matgrasp.candidate_grasps(ma, symmetry=sym), mesh=mesh)
    ax = fig.axes[0]
    assert any(isinstance(c, Poly3DCollection) for c in ax.collections)  # the object
    assert ax.get_legend() is not None and "cm" in ax.get_xlabel()


def test_9_interactive_html_renders_in_chromium(tmp_path):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        pytest.skip("headless Chromium is not installed (scripts/install-system-deps --test installs it)")
    from matgrasp.viz import export_html, interactive_view
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    ma = matgrasp.medial_axis(mesh, samples=2000)
    html = export_html(interactive_view(mesh, ma, title="bottle"), tmp_path / "bottle.html")
    png = tmp_path / "shot.png"
    subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
                    "--enable-unsafe-swiftshader", f"--screenshot={png}", "--window-size=900,700",
                    "--virtual-time-budget=8000", f"file://{html}"], capture_output=True, timeout=120)
    from PIL import Image
    img = np.asarray(Image.open(png).convert("RGB")).astype(float)
    # Not blank: a white page has one colour; the plot has the grey object and coloured spheres.
    assert img.std() > 5
    colours = {tuple(c) for c in (img[::7, ::7] // 32).reshape(-1, 3).astype(int)}
    assert len(colours) > 8


# 10. repr: one line with counts and units.
def test_10_reprs_are_one_line_summaries():
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    ma = matgrasp.medial_axis(mesh, samples=2000)
    sym = matgrasp.local_symmetry(ma)
    cands = matgrasp.candidate_grasps(ma, symmetry=sym, max_seeds=2)
    hand = matgrasp.load_hand("armar3_right")
    trials = matgrasp.try_grasps(mesh, hand, cands)
    gs = matgrasp.plan_grasps(mesh, medial_axis=ma, max_seeds=2)
    for obj, words in ((mesh, "cm"), (mesh.report, "cm"), (ma, "mm"), (sym, "axis"), (cands, "rim"),
                       (trials, "force closure"), (gs, "force closure"), (hand, "DoF"),
                       (matgrasp.prepare(mesh), "cm")):
        text = repr(obj)
        assert "\n" not in text and " at 0x" not in text and len(text) < 200 and words in text, text
