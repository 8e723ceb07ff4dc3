// The grasp trial on shapes whose answer is known: a parallel-jaw gripper on a cube, the ARMAR
// hand on a cylinder, a hand placed deep inside an object, determinism, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "matgrasp/grasp/trial.hpp"
#include "matgrasp/geometry/mesh_queries.hpp"
#include "../test_shapes.hpp"

using namespace matgrasp;
using matgrasp::test::kHandsDir;

namespace {

// Cylinder of radius r and length len along y, centred at the origin, n sides.
TriangleMesh cylinder_y(double r, double len, int n) {
  Points v(2 * n + 2, 3);
  test::LongFaces f(4 * n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    v.row(i) << r * std::cos(t), -len / 2, r * std::sin(t);
    v.row(n + i) << r * std::cos(t), len / 2, r * std::sin(t);
  }
  v.row(2 * n) << 0, -len / 2, 0;
  v.row(2 * n + 1) << 0, len / 2, 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    f.row(4 * i) << i, j, n + j;
    f.row(4 * i + 1) << i, n + j, n + i;
    f.row(4 * i + 2) << 2 * n, j, i;
    f.row(4 * i + 3) << 2 * n + 1, n + i, n + j;
  }
  return make_mesh(v, f);  // repair orients it outward whichever way the faces ran
}

// One row of GraspTrials as a value, so each test reads like the single grasp it checks.
struct OneTrial {
  Eigen::Matrix4d pose;
  Vector dofs;
  Points contacts, normals;
  double epsilon, volume, retract;
  GraspStatus status;
  int candidate;
};

std::vector<OneTrial> run_trials(const TriangleMesh& mesh, const HandModel& hand, const Candidates& c,
                                 const GraspTrialOptions& o = {}) {
  const GraspTrials t = try_grasps(PreparedObject(mesh), hand, c, o);
  std::vector<OneTrial> out;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    OneTrial r;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) r.pose(a, b) = t.poses(i, 4 * a + b);
    r.dofs = t.joint_values.row(i).transpose();
    const auto from = t.contact_offsets[i], n = t.contact_offsets[i + 1] - from;
    r.contacts = t.contact_points.middleRows(from, n);
    r.normals = t.contact_normals.middleRows(from, n);
    r.epsilon = t.epsilon[i];
    r.volume = t.volume[i];
    r.retract = t.retract[i];
    r.status = static_cast<GraspStatus>(t.status[i]);
    r.candidate = static_cast<int>(i);
    out.push_back(r);
  }
  return out;
}

Candidates one_candidate(const Vec3& target, const Vec3& approach, const Vec3& orientation) {
  Candidates c;
  c.targets = target.transpose();
  c.approaches = approach.normalized().transpose();
  c.orientations = orientation.normalized().transpose();
  return c;
}

// World AABB of every collision shape (boxes only) at the result's pose and DoFs.
std::vector<Eigen::AlignedBox3d> shape_boxes(const HandModel& hand, const OneTrial& r) {
  const auto links = hand.link_poses(r.dofs);
  const Eigen::Isometry3d pose(r.pose);
  std::vector<Eigen::AlignedBox3d> out;
  for (const CollisionShape& s : hand.collision_shapes()) {
    EXPECT_EQ(s.type, ShapeType::Box);
    Eigen::AlignedBox3d b;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner(((k & 1) ? 0.5 : -0.5) * s.size.x(), ((k & 2) ? 0.5 : -0.5) * s.size.y(),
                        ((k & 4) ? 0.5 : -0.5) * s.size.z());
      b.extend(pose * links[s.link] * s.local * corner);
    }
    out.push_back(b);
  }
  return out;
}

// The lowest z of any hand shape at the result's pose and DoFs (its boxes' corners).
double lowest_z(const HandModel& hand, const OneTrial& r) {
  double low = 1e9;
  for (const auto& b : shape_boxes(hand, r)) low = std::min(low, b.min().z());
  return low;
}

Points shape_centres(const HandModel& hand, const OneTrial& r) {
  const auto links = hand.link_poses(r.dofs);
  const Eigen::Isometry3d pose(r.pose);
  Points c(hand.collision_shapes().size(), 3);
  for (size_t i = 0; i < hand.collision_shapes().size(); ++i) {
    const CollisionShape& s = hand.collision_shapes()[i];
    c.row(i) = (pose * links[s.link] * s.local).translation().transpose();
  }
  return c;
}

// Separating-axis test of two boxes (full edge lengths), overlapping by more than tol.
bool boxes_overlap(const Eigen::Isometry3d& ta, const Vec3& sa, const Eigen::Isometry3d& tb, const Vec3& sb,
                   double tol) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(ta.linear().col(i));
    axes.push_back(tb.linear().col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(ta.linear().col(i).cross(tb.linear().col(j)));
  }
  const Vec3 d = tb.translation() - ta.translation();
  for (Vec3 n : axes) {
    if (n.norm() < 1e-9) continue;
    n.normalize();
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += 0.5 * sa[i] * std::abs(ta.linear().col(i).dot(n));
      rb += 0.5 * sb[i] * std::abs(tb.linear().col(i).dot(n));
    }
    if (std::abs(d.dot(n)) > ra + rb - tol) return false;
  }
  return true;
}

// Pairs of the hand's box shapes overlapping at dofs, skipping those on the same or adjacent
// links and those that already overlap at the open preshape.
int self_overlaps(const HandModel& hand, const Vector& dofs) {
  const auto& cs = hand.collision_shapes();
  const auto open = hand.link_poses(hand.open_preshape()), now = hand.link_poses(dofs);
  auto parent = [&](int l) {
    const int j = hand.links()[l].parent_joint;
    return j < 0 ? -1 : hand.joints()[j].parent_link;
  };
  int count = 0;
  for (size_t a = 0; a < cs.size(); ++a)
    for (size_t b = a + 1; b < cs.size(); ++b) {
      const int la = cs[a].link, lb = cs[b].link;
      if (la == lb || parent(la) == lb || parent(lb) == la) continue;
      if (boxes_overlap(open[la] * cs[a].local, cs[a].size, open[lb] * cs[b].local, cs[b].size, 0)) continue;
      count += boxes_overlap(now[la] * cs[a].local, cs[a].size, now[lb] * cs[b].local, cs[b].size, 1e-6);
    }
  return count;
}

}  // namespace

// ARMAR closing on air (the object far away): with self_collision the fingers stop where they
// meet each other; without, every DoF reaches its limit and links pass through each other.
TEST(GraspTrial, SelfCollisionStopsFingers) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh cube = test::box(0.01, 0.01, 0.01);
  const Candidates far = one_candidate(Vec3(0, 0, 0.5), -Vec3::UnitZ(), Vec3::UnitY());
  GraspTrialOptions o;
  const OneTrial on = run_trials(cube, *hand, far, o)[0];
  o.self_collision = false;
  const OneTrial off = run_trials(cube, *hand, far, o)[0];
  EXPECT_EQ(on.status, GraspStatus::no_contact);
  EXPECT_EQ(off.status, GraspStatus::no_contact);
  EXPECT_TRUE(off.dofs.isApprox(hand->closed_preshape()));
  EXPECT_GT(self_overlaps(*hand, off.dofs), 0);
  EXPECT_EQ(self_overlaps(*hand, on.dofs), 0);
  EXPECT_LT(on.dofs.sum(), off.dofs.sum());
}

// A 4 cm cube between the jaws: approach -z through the centre, +y along the jaw faces, so the
// jaws close along x. The open hand does not touch the cube (the palm ends 1 cm above it), so
// there is no retract; the single DoF closes both jaws until they touch the x faces. Point
// contacts (patch_grid 0; a gripper's own default is patches: PatchGridDefaultsToTheHands).
TEST(GraspTrial, ParallelJawOnCube) {
  const auto hand = load_hand("parallel_jaw", kHandsDir);
  const TriangleMesh cube = test::box(0.02, 0.02, 0.02);
  GraspTrialOptions point;
  point.patch_grid = 0;
  const auto results = run_trials(cube, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), point);
  ASSERT_EQ(results.size(), 1u);
  const OneTrial& r = results[0];
  EXPECT_EQ(r.candidate, 0);
  EXPECT_NEAR(r.retract, 0.0, 1e-12);
  // Jaw faces 45 mm from the centre when open: they close by 25 mm less a gap < 0.2 mm.
  ASSERT_EQ(r.dofs.size(), 1);
  EXPECT_LE(r.dofs[0], 0.025);
  EXPECT_GT(r.dofs[0], 0.025 - 2e-4);
  // Collision-free: every shape's box stays out of the cube (axis-aligned, so exact).
  const Eigen::AlignedBox3d object(Vec3::Constant(-0.02), Vec3::Constant(0.02));
  for (const auto& b : shape_boxes(*hand, r)) EXPECT_FALSE(b.intersection(object).volume() > 1e-15);
  // One contact per jaw, on opposite x faces, with inward normals.
  ASSERT_EQ(r.contacts.rows(), 2);
  int plus = r.contacts(0, 0) > 0 ? 0 : 1;
  EXPECT_NEAR(r.contacts(plus, 0), 0.02, 2e-4);
  EXPECT_NEAR(r.contacts(1 - plus, 0), -0.02, 2e-4);
  EXPECT_NEAR(r.normals(plus, 0), -1.0, 1e-9);
  EXPECT_NEAR(r.normals(1 - plus, 0), 1.0, 1e-9);
  // Two point contacts leave the torque about the line through them unresisted: rank < 6,
  // epsilon 0 (force-closure facts). Face contacts give one point each here (the nearest
  // point of each jaw), so the test reports exactly that.
  EXPECT_EQ(r.status, GraspStatus::not_force_closure);
  EXPECT_EQ(r.epsilon, 0.0);
}

// patch_grid -1 (the default) is the hand's own: kDefaultPatchGrid for a gripper (one DoF
// closing two opposing jaws), 0 for a hand with round fingertips. The parallel jaw on the cube
// then touches each face at the cells of its 3 x 3 grid that lie on it (two rows of three:
// the 50 mm tall pad reaches above the 40 mm cube, its top row 1.7 mm over the edge) besides
// its nearest point, which resists the turn about the squeeze axis: force closure.
TEST(GraspTrial, PatchGridDefaultsToTheHands) {
  const auto jaw = load_hand("parallel_jaw", kHandsDir);
  const auto armar = load_hand("armar3_right", kHandsDir);
  const GraspTrialOptions o;
  ASSERT_EQ(o.patch_grid, -1);
  EXPECT_EQ(resolved_patch_grid(*jaw, o), kDefaultPatchGrid);
  EXPECT_EQ(resolved_patch_grid(*armar, o), 0);
  GraspTrialOptions two = o;
  two.patch_grid = 2;
  EXPECT_EQ(resolved_patch_grid(*armar, two), 2);
  const TriangleMesh cube = test::box(0.02, 0.02, 0.02);
  const OneTrial r = run_trials(cube, *jaw, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), o)[0];
  EXPECT_EQ(r.status, GraspStatus::force_closure);
  EXPECT_GT(r.epsilon, 0.0);
  int plus = 0, minus = 0;
  for (Eigen::Index i = 0; i < r.contacts.rows(); ++i) {
    EXPECT_NEAR(std::abs(r.contacts(i, 0)), 0.02, 2e-4);
    (r.contacts(i, 0) > 0 ? plus : minus) += 1;
  }
  EXPECT_GE(plus, 6);
  EXPECT_GE(minus, 6);
}

// A 10 cm tall box: the open palm starts 2 cm deep in it, so the hand retracts and the
// bisection leaves the palm touching the top face (gap under gap_tolerance), then the jaws
// close. Three non-collinear frictional point contacts (palm pushing down, two opposed jaws)
// span the wrench space: force closure (point contacts, patch_grid 0).
TEST(GraspTrial, ParallelJawRetractsToTouchWithPalm) {
  const auto hand = load_hand("parallel_jaw", kHandsDir);
  const TriangleMesh box = test::box(0.02, 0.02, 0.05);
  GraspTrialOptions o;
  o.patch_grid = 0;
  const OneTrial r = run_trials(box, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), o)[0];
  // Palm bottom 3 cm above the centre at the start, top face at 5 cm.
  EXPECT_GE(r.retract, 0.02);
  EXPECT_LE(r.retract, 0.02 + o.gap_tolerance);
  const Eigen::AlignedBox3d object(Vec3(-0.02, -0.02, -0.05), Vec3(0.02, 0.02, 0.05));
  for (const auto& b : shape_boxes(*hand, r)) EXPECT_FALSE(b.intersection(object).volume() > 1e-15);
  ASSERT_EQ(r.contacts.rows(), 3);
  int top = 0, sides = 0;
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (std::abs(r.contacts(i, 2) - 0.05) < 1e-9) {
      ++top;
      EXPECT_NEAR(r.normals(i, 2), -1.0, 1e-9);
    } else {
      ++sides;
      EXPECT_NEAR(std::abs(r.contacts(i, 0)), 0.02, 2e-4);
      EXPECT_NEAR(r.normals(i, 0), r.contacts(i, 0) > 0 ? -1.0 : 1.0, 1e-9);
    }
  }
  EXPECT_EQ(top, 1);
  EXPECT_EQ(sides, 2);
  EXPECT_EQ(r.status, GraspStatus::force_closure);
  EXPECT_GT(r.epsilon, 0.0);
}

// The same grasp with contact patches: each jaw face samples a grid where it lies flat on the
// cube, so the grasp resists torsion about the jaw axis and is force closure.
TEST(GraspTrial, ParallelJawPatchesOnCube) {
  const auto hand = load_hand("parallel_jaw", kHandsDir);
  const TriangleMesh cube = test::box(0.02, 0.02, 0.02);
  GraspTrialOptions o;
  o.patch_grid = 3;
  o.quality.method = EpsilonMethod::Hull;
  const OneTrial r = run_trials(cube, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), o)[0];
  ASSERT_GT(r.contacts.rows(), 4);
  int plus = 0, minus = 0;
  for (Eigen::Index i = 0; i < r.contacts.rows(); ++i) {
    const double x = r.contacts(i, 0);
    ASSERT_NEAR(std::abs(x), 0.02, 1e-12);  // on the x faces, nowhere else
    EXPECT_NEAR(r.normals(i, 0), x > 0 ? -1.0 : 1.0, 1e-9);
    (x > 0 ? plus : minus)++;
  }
  EXPECT_GE(plus, 3);
  EXPECT_GE(minus, 3);
  EXPECT_EQ(r.status, GraspStatus::force_closure);
  EXPECT_GT(r.epsilon, 0.0);
  EXPECT_GT(r.volume, 0.0);
}

// ARMAR hand around a cylinder of radius 2.5 cm lying along the hand's y axis, approached
// perpendicular to the axis: the hand retracts to touch, the fingers wrap the cylinder.
TEST(GraspTrial, ArmarOnCylinder) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh cyl = cylinder_y(0.025, 0.25, 48);
  const auto results = run_trials(cyl, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()));
  const OneTrial& r = results[0];
  EXPECT_GE(r.contacts.rows(), 3);
  EXPECT_EQ(r.status, GraspStatus::force_closure);
  EXPECT_GT(r.epsilon, 0.0);
  // Contacts lie on the surface, normals point inward.
  for (Eigen::Index i = 0; i < r.contacts.rows(); ++i) {
    const Vec3 p = r.contacts.row(i), n = r.normals.row(i);
    EXPECT_LE(std::hypot(p.x(), p.z()), 0.025 + 1e-9);
    EXPECT_LT(n.dot(Vec3(p.x(), 0, p.z())), 0.0);
  }
  // The hand's +y axis follows the candidate orientation.
  EXPECT_NEAR((r.pose.block<3, 1>(0, 1).dot(Vec3::UnitY())), 1.0, 1e-9);
  const Points centres = shape_centres(*hand, r);
  EXPECT_FALSE(points_inside(cyl, centres).any());
  EXPECT_EQ(self_overlaps(*hand, r.dofs), 0);
  // No penetration anywhere: a 7x7x7 grid through every (box) shape stays out of the
  // polygon's inscribed cylinder, which lies inside the mesh.
  const double inner = 0.025 * std::cos(M_PI / 48) - 1e-6;
  const auto links = hand->link_poses(r.dofs);
  const Eigen::Isometry3d pose(r.pose);
  for (const CollisionShape& s : hand->collision_shapes()) {
    ASSERT_EQ(s.type, ShapeType::Box);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        for (int k = 0; k < 7; ++k) {
          const Vec3 local = (Vec3(i, j, k) / 6.0 - Vec3::Constant(0.5)).cwiseProduct(s.size);
          const Vec3 p = pose * links[s.link] * s.local * local;
          EXPECT_FALSE(std::hypot(p.x(), p.z()) < inner && std::abs(p.y()) < 0.125)
              << "shape on link " << hand->links()[s.link].name << " penetrates at " << p.transpose();
        }
  }
}

// The whole open hand starts inside a 50 cm cube, where FCL sees no surface crossing: the
// inside test must still drive the retract until the fingertips clear the top face.
TEST(GraspTrial, StartInsideRetractsOut) {
  const auto hand = load_hand("parallel_jaw", kHandsDir);
  const TriangleMesh big = test::box(0.25, 0.25, 0.25);
  GraspTrialOptions point;  // one contact per fingertip
  point.patch_grid = 0;
  const auto results = run_trials(big, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), point);
  const OneTrial& r = results[0];
  // Fingertips 2 cm past the gcp: out of the cube after 0.25 + 0.02 m, give or take the gap.
  EXPECT_GE(r.retract, 0.27 - 1e-9);
  EXPECT_LE(r.retract, 0.27 + 2e-4);
  EXPECT_FALSE(points_inside(big, shape_centres(*hand, r)).any());
  const Eigen::AlignedBox3d object(Vec3::Constant(-0.25), Vec3::Constant(0.25));
  for (const auto& b : shape_boxes(*hand, r)) EXPECT_FALSE(b.intersection(object).volume() > 1e-15);
  // The retract stops when the fingertips touch the top face; the jaws then close on air
  // with their tips sliding over it: two contacts on the top face, pushing down only.
  ASSERT_EQ(r.contacts.rows(), 2);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.contacts(i, 2), 0.25, 1e-9);
    EXPECT_NEAR(r.normals(i, 2), -1.0, 1e-9);
  }
  EXPECT_EQ(r.status, GraspStatus::not_force_closure);

  // Beyond max_retract the candidate is given up.
  GraspTrialOptions o;
  o.max_retract = 0.1;
  EXPECT_EQ(run_trials(big, *hand, one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY()), o)[0].status,
            GraspStatus::collision_after_retract);
}

TEST(GraspTrial, ParallelEqualsSerial) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh cyl = cylinder_y(0.025, 0.25, 48);
  Candidates c;
  const int m = 24;
  c.targets.resize(m, 3);
  c.approaches.resize(m, 3);
  c.orientations.resize(m, 3);
  for (int i = 0; i < m; ++i) {
    const double t = 2 * M_PI * i / m;
    c.targets.row(i) << 0, 0.1 * (i % 5) / 5.0 - 0.05, 0;
    c.approaches.row(i) << std::cos(t), 0, std::sin(t);
    c.orientations.row(i) << 0, (i % 2) ? 1 : -1, 0;
  }
  for (int patch : {0, 2}) {
    GraspTrialOptions serial, parallel;
    serial.threads = 1;
    parallel.threads = 3;
    serial.patch_grid = parallel.patch_grid = patch;
    const auto a = run_trials(cyl, *hand, c, serial), b = run_trials(cyl, *hand, c, parallel);
    ASSERT_EQ(a.size(), b.size());
    int closures = 0;
    for (int i = 0; i < m; ++i) {
      EXPECT_EQ(a[i].candidate, i);
      EXPECT_EQ(a[i].status, b[i].status);
      EXPECT_EQ(a[i].pose, b[i].pose);
      EXPECT_EQ(a[i].dofs, b[i].dofs);
      EXPECT_EQ(a[i].contacts, b[i].contacts);
      EXPECT_EQ(a[i].normals, b[i].normals);
      EXPECT_EQ(a[i].epsilon, b[i].epsilon);
      closures += a[i].status == GraspStatus::force_closure;
    }
    EXPECT_GT(closures, 0);
  }
}

TEST(GraspTrial, BadInputThrows) {
  const auto hand = load_hand("parallel_jaw", kHandsDir);
  const TriangleMesh cube = test::box(0.02, 0.02, 0.02);
  const Candidates good = one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY());
  auto with = [](auto change) {
    GraspTrialOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.quality.mu = -0.1; })), std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.quality.cone_edges = 2; })), std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.retract_step = 0; })), std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.contact_distance = 1e-5; })),
               std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.threads = -1; })), std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.patch_grid = -2; })), std::invalid_argument);
  EXPECT_THROW(run_trials(cube, *hand, good, with([](auto& o) { o.patch_grid = 33; })), std::invalid_argument);
  Candidates c = good;
  c.orientations = -Vec3::UnitZ().transpose();
  EXPECT_THROW(run_trials(cube, *hand, c), std::invalid_argument);
  c = good;
  c.targets(0, 0) = NAN;
  EXPECT_THROW(run_trials(cube, *hand, c), std::invalid_argument);
  c = good;
  c.approaches.resize(0, 3);
  EXPECT_THROW(run_trials(cube, *hand, c), std::invalid_argument);
  TriangleMesh open = cube;
  open.faces.conservativeResize(10, 3);
  EXPECT_THROW(run_trials(open, *hand, good), MeshError);
  // No candidates: no results, no error.
  Candidates none;
  none.targets.resize(0, 3);
  none.approaches.resize(0, 3);
  none.orientations.resize(0, 3);
  EXPECT_TRUE(run_trials(cube, *hand, none).empty());
}

// The table: a flat box (10 x 6 x 4 cm) resting on the plane z = -0.02 of its frame, grasped
// from the top by the ARMAR hand across its 6 cm width. With the table given, no point of any
// hand shape ends below the plane (the box shapes' corners are their lowest points); without
// it, the fingers close through it. From below, or sideways at table height (the hand is
// wider than the 2 cm between the box's middle and the table), the hand cannot be placed.
TEST(GraspTrial, SupportPlaneKeepsTheHandAboveTheTable) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh box = test::box(0.05, 0.03, 0.02);
  GraspTrialOptions on_table;
  on_table.support_normal = Vec3::UnitZ();
  on_table.support_offset = -0.02;
  const Candidates top = one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitX());
  const OneTrial free = run_trials(box, *hand, top)[0];
  const OneTrial held = run_trials(box, *hand, top, on_table)[0];
  EXPECT_LT(lowest_z(*hand, free), -0.02 - 0.005);  // the fingertips end well below the table top
  EXPECT_NE(held.status, GraspStatus::support_collision);
  EXPECT_GE(lowest_z(*hand, held), -0.02 - 1e-9);
  // Without the table the palm meets the box top; with it the open fingers, which reach
  // past the palm along the approach, hold the hand higher: it backs out until they clear
  // the table (bisected to the gap tolerance, as for the object).
  EXPECT_GT(held.retract, free.retract + 0.005);
  EXPECT_LE((held.dofs - hand->open_preshape()).cwiseAbs().sum(),
            (free.dofs - hand->open_preshape()).cwiseAbs().sum());

  const OneTrial below = run_trials(box, *hand, one_candidate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX()), on_table)[0];
  EXPECT_EQ(below.status, GraspStatus::support_collision);
  EXPECT_EQ(below.contacts.rows(), 0);
  const OneTrial side = run_trials(box, *hand, one_candidate(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX()), on_table)[0];
  EXPECT_EQ(side.status, GraspStatus::support_collision);
  // The same side approach without the table is placed (touching the box).
  EXPECT_NE(run_trials(box, *hand, one_candidate(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX()))[0].status,
            GraspStatus::support_collision);

  GraspTrialOptions bad;
  bad.support_normal = Vec3(std::nan(""), 0, 1);
  EXPECT_THROW(try_grasps(PreparedObject(box), *hand, top, bad), std::invalid_argument);
  bad.support_normal = Vec3::UnitZ();
  bad.support_offset = std::numeric_limits<double>::infinity();
  EXPECT_THROW(try_grasps(PreparedObject(box), *hand, top, bad), std::invalid_argument);
}

// palm_clearance: a 10 x 6 x 12 cm box standing on the table plane z = -0.06, the ARMAR hand
// from the side 3 cm above the table, where its palm would reach under the table top: the
// hand is lifted until the shapes no DoF moves (palm, base: the same at the open and the
// closed preshape) clear the table by palm_clearance; the fingers only have to clear it.
// Without the option the palm ends lower than that.
TEST(GraspTrial, PalmClearanceKeepsThePalmThatFarAboveTheTable) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh box = test::box(0.05, 0.03, 0.06);
  const auto open_links = hand->link_poses(hand->open_preshape());
  const auto closed_links = hand->link_poses(hand->closed_preshape());
  auto palm_low = [&](const OneTrial& r) {
    const auto boxes = shape_boxes(*hand, r);
    double low = 1e9;
    int palm_shapes = 0;
    for (size_t i = 0; i < boxes.size(); ++i) {
      const int link = hand->collision_shapes()[i].link;
      if (!open_links[link].isApprox(closed_links[link], 1e-12)) continue;  // a finger
      low = std::min(low, boxes[i].min().z());
      ++palm_shapes;
    }
    EXPECT_GT(palm_shapes, 0);
    return low;
  };
  GraspTrialOptions flat, raised;
  flat.support_normal = raised.support_normal = Vec3::UnitZ();
  flat.support_offset = raised.support_offset = -0.06;
  raised.palm_clearance = 0.01;
  const Candidates side = one_candidate(Vec3(0, 0, -0.03), Vec3::UnitY(), Vec3::UnitX());
  const OneTrial a = run_trials(box, *hand, side, flat)[0];
  const OneTrial b = run_trials(box, *hand, side, raised)[0];
  ASSERT_NE(a.status, GraspStatus::support_collision);
  ASSERT_NE(b.status, GraspStatus::support_collision);
  EXPECT_GE(palm_low(a), -0.06 - 1e-9);
  EXPECT_LT(palm_low(a), -0.05 - 1e-3);
  EXPECT_GE(palm_low(b), -0.05 - 1e-9);
  EXPECT_GE(lowest_z(*hand, b), -0.06 - 1e-9);
  EXPECT_GT(b.pose(2, 3), a.pose(2, 3) + 1e-3);

  for (double bad : {-0.001, std::nan(""), std::numeric_limits<double>::infinity()}) {
    GraspTrialOptions o = raised;
    o.palm_clearance = bad;
    EXPECT_THROW(try_grasps(PreparedObject(box), *hand, side, o), std::invalid_argument);
  }
}

// A support plane given with a non-unit normal means the same plane (n . x = offset scaled).
TEST(GraspTrial, SupportPlaneNormalIsNormalised) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh box = test::box(0.05, 0.03, 0.02);
  GraspTrialOptions unit, scaled;
  unit.support_normal = Vec3::UnitZ();
  unit.support_offset = -0.02;
  scaled.support_normal = 4.0 * Vec3::UnitZ();
  scaled.support_offset = -0.08;
  const Candidates top = one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitX());
  const OneTrial a = run_trials(box, *hand, top, unit)[0], b = run_trials(box, *hand, top, scaled)[0];
  EXPECT_EQ(a.status, b.status);
  EXPECT_LE((a.dofs - b.dofs).cwiseAbs().maxCoeff(), 1e-12);
}

// The same flat box from the top, the hand turned so the fingers curl across its 6 cm width:
// placed with the curled fingertips just off the table, the fingers meet the table before
// the box and the grasp is not force closure. lift_off_support raises the hand until the
// closing (made against the box alone) clears the table, and the grasp closes: force
// closure, the hand higher, nothing below the table. The hand is not raised when off.
TEST(GraspTrial, LiftOffSupportClosesWhereTheTableStoppedTheFingers) {
  const auto hand = load_hand("armar3_right", kHandsDir);
  const TriangleMesh box = test::box(0.05, 0.03, 0.02);
  GraspTrialOptions lifted, stopped;
  lifted.support_normal = stopped.support_normal = Vec3::UnitZ();
  lifted.support_offset = stopped.support_offset = -0.02;
  stopped.lift_off_support = false;
  const Candidates top = one_candidate(Vec3::Zero(), -Vec3::UnitZ(), Vec3::UnitY());
  const OneTrial before = run_trials(box, *hand, top, stopped)[0];
  const OneTrial after = run_trials(box, *hand, top, lifted)[0];
  EXPECT_NE(before.status, GraspStatus::force_closure);
  EXPECT_EQ(after.status, GraspStatus::force_closure);
  EXPECT_GT(after.pose(2, 3), before.pose(2, 3) + 1e-3);
  // straight up: the orientation and the horizontal position are those placed
  EXPECT_LE((after.pose.block<3, 3>(0, 0) - before.pose.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((after.pose.block<2, 1>(0, 3) - before.pose.block<2, 1>(0, 3)).norm(), 1e-12);
  EXPECT_GE(lowest_z(*hand, after), -0.02 - 1e-9);
  EXPECT_GE(after.contacts.rows(), 3);
}
