// HandModel from URDF (through urdfdom and TinyXML): links, joints, mimic chains, DoF limits, frames.
#include "matgrasp/robot/hand.hpp"

#include "robot/hand_mesh.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace matgrasp {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument(source + ": " + what);
}

// urdfdom reports why a file does not parse only through console_bridge's log and then
// returns null. Catch the log so the exception can say why, and so tests and notebooks do
// not get stray stderr lines. console_bridge's handler is process-global, hence the lock.
class CaptureLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  static std::mutex log_mutex;
  CaptureLog capture;
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  {
    std::lock_guard<std::mutex> lock(log_mutex);
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      thrown = e.what();
    }
    console_bridge::useOutputHandler(previous);
  }
  if (!model) {
    std::string why = !thrown.empty() ? thrown : capture.messages;
    fail(source, "not a valid URDF" + (why.empty() ? std::string() : " (urdfdom: " + why + ")"));
  }
  return model;
}

// What urdfdom does not keep: the document order of the joints (DoFs are numbered in the order
// the URDF lists them, as a reader expects, not urdfdom's alphabetical child order), and a
// clear message for XML that is not well formed or for a collision mesh without a filename
// (which urdfdom would refuse without saying which link).
struct XmlScan {
  std::vector<std::string> joint_order;
};

// The joints must form a tree: urdfdom links parents to children with shared pointers, so a
// joint whose child is its own parent, or a loop of joints, leaks the whole model (found by
// fuzzing); two parents for one link would be silently resolved. Refused here, before urdfdom.
void check_joint_graph(const TiXmlElement& robot, const std::string& source) {
  std::unordered_map<std::string, std::string> parent_of;  // child link -> parent link
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    const char* name = j->Attribute("name");
    const std::string joint = name ? "joint '" + std::string(name) + "'" : "a joint";
    if (!parent || !child) fail(source, "not a valid URDF: " + joint + " needs <parent link=...> and <child link=...>");
    if (std::string(parent) == child) fail(source, "not a valid URDF: " + joint + " connects link '" + parent + "' to itself");
    if (!parent_of.emplace(child, parent).second)
      fail(source, "not a valid URDF: link '" + std::string(child) + "' is the child of two joints (a URDF is a tree)");
  }
  for (const auto& start : parent_of) {
    // Walking up from any link must end at a root within as many steps as there are joints.
    std::string at = start.first;
    size_t steps = 0;
    for (auto it = parent_of.find(at); it != parent_of.end(); it = parent_of.find(at)) {
      at = it->second;
      if (++steps > parent_of.size())
        fail(source, "not a valid URDF: the joints form a loop through link '" + start.first + "' (a URDF is a tree)");
    }
  }
}

// TinyXML 2.6 trusts UTF-8 lead bytes and reads past the end of text that ends in a broken
// sequence (a heap overflow found by fuzzing under AddressSanitizer): only well-formed UTF-8
// without NUL bytes reaches it, or urdfdom (which parses with TinyXML too).
void check_utf8(const std::string& xml, const std::string& source) {
  const auto* b = reinterpret_cast<const unsigned char*>(xml.data());
  const size_t n = xml.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    bool ok = c != 0 && extra >= 0 && i + extra < n;
    for (int k = 1; ok && k <= extra; ++k) ok = (b[i + k] & 0xC0) == 0x80;
    if (!ok) fail(source, "not valid UTF-8 text (byte " + std::to_string(i) + ")");
    i += static_cast<size_t>(extra) + 1;
  }
}

// The numbers of a whitespace-separated attribute ("0.01 0.02 0.03"), or none if any token is
// not a finite number.
std::vector<double> numbers(const char* text) {
  std::vector<double> out;
  std::istringstream in(text ? text : "");
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) return {};
    out.push_back(v);
  }
  return out;
}

// One <collision>'s geometry as urdfdom would read it, or why not: urdfdom drops a collision
// element whose geometry it cannot parse (a box with two sizes, a cylinder without a length, a
// <capsule>, a mesh scale of one number) with a log line only, and the link then has no shape:
// plans would pass through that finger.
std::string geometry_problem(const TiXmlElement& collision) {
  const TiXmlElement* g = collision.FirstChildElement("geometry");
  if (!g) return "collision without <geometry>";
  const TiXmlElement* shape = g->FirstChildElement();
  if (!shape) return "collision <geometry> is empty (box, cylinder, sphere or mesh expected)";
  const std::string kind = shape->Value();
  auto count_is = [&](const char* attribute, size_t n) {
    const char* a = shape->Attribute(attribute);
    return a && numbers(a).size() == n;
  };
  if (kind == "box") return count_is("size", 3) ? "" : "collision <box> needs size=\"x y z\" (three numbers)";
  if (kind == "cylinder")
    return count_is("radius", 1) && count_is("length", 1) ? "" : "collision <cylinder> needs a radius and a length";
  if (kind == "sphere") return count_is("radius", 1) ? "" : "collision <sphere> needs a radius";
  if (kind == "mesh") {
    if (!shape->Attribute("filename")) return "collision <mesh> with no filename";
    if (shape->Attribute("scale") && !count_is("scale", 3))
      return "collision <mesh> scale must be three numbers (\"sx sy sz\")";
    return "";
  }
  return "unsupported collision geometry <" + kind + "> (box, cylinder, sphere or mesh)";
}

XmlScan scan_xml(const std::string& xml, const std::string& source) {
  check_utf8(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream o;
    o << "not well-formed XML: " << doc.ErrorDesc() << " (line " << doc.ErrorRow() << ", column "
      << doc.ErrorCol() << ")";
    fail(source, o.str());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) fail(source, "not a URDF: no <robot> element");
  XmlScan scan;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    if (const char* n = j->Attribute("name")) scan.joint_order.emplace_back(n);
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* link = l->Attribute("name");
    for (const TiXmlElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      const std::string problem = geometry_problem(*c);
      if (!problem.empty()) fail(source, "link '" + std::string(link ? link : "?") + "': " + problem);
    }
  }
  check_joint_graph(*robot, source);
  return scan;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return t;
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

// Builds a HandModel step by step; a friend so HandModel itself stays without setters.
struct HandModelBuilder {
  HandModel m;
  const std::string& src;

  std::vector<std::string> order;  // joint names in document order

  std::string mesh_dir;  // where relative mesh paths start

  HandModelBuilder(const std::string& source, std::vector<std::string> joint_order, std::string mesh_folder)
      : src(source), order(std::move(joint_order)), mesh_dir(std::move(mesh_folder)) {
    m.source_ = source;
    for (size_t i = 0; i < order.size(); ++i) order_index.emplace(order[i], i);
  }

  std::unordered_map<std::string, size_t> order_index;

  size_t position(const std::string& joint) const {
    auto it = order_index.find(joint);
    return it == order_index.end() ? order.size() : it->second;
  }

  void add_shapes(const urdf::Link& link, int index) {
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry) fail(src, "link '" + link.name + "': collision without geometry");
      CollisionShape s;
      s.link = index;
      s.local = to_isometry(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& d = static_cast<const urdf::Box&>(*c->geometry).dim;
          s.type = ShapeType::Box;
          s.size = Vec3(d.x, d.y, d.z);
          if (!(finite_positive(d.x) && finite_positive(d.y) && finite_positive(d.z)))
            fail(src, "link '" + link.name + "': box sizes must be positive");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = static_cast<const urdf::Cylinder&>(*c->geometry);
          s.type = ShapeType::Cylinder;
          s.size = Vec3(g.radius, g.length, 0.0);
          if (!(finite_positive(g.radius) && finite_positive(g.length)))
            fail(src, "link '" + link.name + "': cylinder radius and length must be positive");
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& g = static_cast<const urdf::Sphere&>(*c->geometry);
          s.type = ShapeType::Sphere;
          s.size = Vec3(g.radius, 0.0, 0.0);
          if (!finite_positive(g.radius))
            fail(src, "link '" + link.name + "': sphere radius must be positive");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& g = static_cast<const urdf::Mesh&>(*c->geometry);
          const std::string file = detail::resolve_mesh_file(g.filename, mesh_dir, src, link.name);
          detail::load_mesh_shape(file, Vec3(g.scale.x, g.scale.y, g.scale.z), src, link.name, s);
          break;
        }
        default:
          fail(src, "link '" + link.name + "': unsupported collision geometry type");
      }
      m.shapes_.push_back(s);
    }
  }

  void add_joint(const urdf::Joint& j, int parent, int child) {
    HandJoint h;
    h.name = j.name;
    h.parent_link = parent;
    h.child_link = child;
    h.origin = to_isometry(j.parent_to_joint_origin_transform);
    switch (j.type) {
      case urdf::Joint::FIXED: h.type = JointType::Fixed; break;
      case urdf::Joint::REVOLUTE: h.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: h.type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: h.type = JointType::Prismatic; break;
      default:
        fail(src, "joint '" + j.name + "': only fixed, revolute, continuous and prismatic "
                  "joints are supported (floating and planar are not)");
    }
    if (h.type != JointType::Fixed) {
      Vec3 a(j.axis.x, j.axis.y, j.axis.z);
      if (!a.allFinite() || a.norm() < 1e-12) fail(src, "joint '" + j.name + "': zero axis");
      h.axis = a.normalized();
      if (h.type == JointType::Continuous) {
        h.lower = -M_PI;
        h.upper = M_PI;
      } else {
        if (!j.limits) fail(src, "joint '" + j.name + "': no <limit>");
        h.lower = j.limits->lower;
        h.upper = j.limits->upper;
        if (!std::isfinite(h.lower) || !std::isfinite(h.upper) || h.lower > h.upper) {
          std::ostringstream o;
          o << "joint '" << j.name << "': limits must be finite with lower <= upper, got "
            << h.lower << " .. " << h.upper;
          fail(src, o.str());
        }
      }
      h.mimic = j.mimic != nullptr;
    }
    m.joints_.push_back(h);
  }

  // Depth first from the root, so a parent link always precedes its children and joint i
  // moves link i + 1: forward kinematics is then a single pass. An explicit stack, not
  // recursion, so a pathologically deep URDF cannot overflow the call stack.
  void add_tree(const urdf::Link& root) {
    struct Pending {
      const urdf::Link* link;
      const urdf::Joint* joint;  // null for the root
      int parent_link;
    };
    std::vector<Pending> stack{{&root, nullptr, -1}};
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const int index = static_cast<int>(m.links_.size());
      int parent_joint = -1;
      if (p.joint) {
        parent_joint = static_cast<int>(m.joints_.size());
        add_joint(*p.joint, p.parent_link, index);
      }
      m.links_.push_back(HandLink{p.link->name, parent_joint});
      add_shapes(*p.link, index);
      std::vector<urdf::JointSharedPtr> children = p.link->child_joints;
      // Reverse document order on the stack pops the first-listed child first.
      std::stable_sort(children.begin(), children.end(),
                       [&](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b) {
                         return position(a->name) > position(b->name);
                       });
      for (const auto& j : children) {
        auto child = std::find_if(p.link->child_links.begin(), p.link->child_links.end(),
                                  [&](const urdf::LinkSharedPtr& l) { return l->name == j->child_link_name; });
        if (child == p.link->child_links.end())
          fail(src, "joint '" + j->name + "': child link '" + j->child_link_name + "' not found");
        stack.push_back(Pending{child->get(), j.get(), index});
      }
    }
  }

  // Every mimic joint, through any chain of mimics, ends at an actuated joint; loops and
  // missing or fixed targets are errors.
  void resolve_mimics(const urdf::ModelInterface& model) {
    std::vector<int> actuated;
    for (int i = 0; i < static_cast<int>(m.joints_.size()); ++i)
      if (m.joints_[i].type != JointType::Fixed && !m.joints_[i].mimic) actuated.push_back(i);
    std::stable_sort(actuated.begin(), actuated.end(), [&](int a, int b) {
      return position(m.joints_[a].name) < position(m.joints_[b].name);
    });
    for (int i : actuated) {
      HandJoint& h = m.joints_[i];
      h.dof = static_cast<int>(m.dofs_.size());
      m.dofs_.push_back(HandDof{h.name, i, h.lower, h.upper});
    }
    std::unordered_map<std::string, int> joint_of;
    for (int i = 0; i < static_cast<int>(m.joints_.size()); ++i) joint_of.emplace(m.joints_[i].name, i);
    for (HandJoint& h : m.joints_) {
      if (h.type == JointType::Fixed || !h.mimic) continue;
      std::vector<std::string> chain{h.name};
      std::unordered_set<std::string> seen{h.name};
      double mult = 1.0, off = 0.0;
      const HandJoint* cur = &h;
      while (cur->mimic) {
        const urdf::JointMimic& mim = *model.getJoint(cur->name)->mimic;
        const auto found = joint_of.find(mim.joint_name);
        if (found == joint_of.end())
          fail(src, "joint '" + cur->name + "' mimics '" + mim.joint_name + "', which does not exist");
        const HandJoint& target = m.joints_[found->second];
        if (target.type == JointType::Fixed)
          fail(src, "joint '" + cur->name + "' mimics '" + mim.joint_name + "', a fixed joint");
        // q_cur = mult_cur * q_target + off_cur, composed into q_h = mult * q_target + off.
        off += mult * mim.offset;
        mult *= mim.multiplier;
        if (!seen.insert(target.name).second) {
          std::string loop;
          for (const auto& n : chain) loop += n + " -> ";
          fail(src, "<mimic> loop: " + loop + target.name);
        }
        chain.push_back(target.name);
        cur = &target;
      }
      h.dof = cur->dof;
      h.multiplier = mult;
      h.offset = off;
    }
    // Checked after the walk so that a URDF whose joints all mimic each other reports the loop.
    if (m.dofs_.empty())
      fail(src, "no actuated joint: every joint is fixed or a <mimic> (a hand needs at least one "
                "revolute, continuous or prismatic joint without <mimic>)");
  }

  // A DoF value is only valid if every joint it drives stays inside that joint's limits, except
  // where a mimic's own limits hold its DoF at open: limits that admit the open value (0) but no
  // room toward closed, for a DoF that closes, are ignored, as ROS's tools ignore a mimic joint's
  // limits (the official Robotiq 2F-85 description gives its inner fingers 0 .. 0.8757 rad with
  // multiplier -1 of a finger joint closing 0 .. 0.8: narrowed, the gripper could not close).
  // Limits no DoF value near open satisfies are still an error.
  // A hand none of whose DoFs can close (a matgrasp-convention URDF whose joints close with -q)
  // is refused: it would load and every trial fail without a word. A DoF whose own joint has no
  // room toward +q is a preshape DoF (the Barrett's spread) and is kept.
  void narrow_dof_limits() {
    constexpr double kRoom = 1e-9;
    for (const HandJoint& h : m.joints_) {
      if (h.type == JointType::Fixed || h.type == JointType::Continuous || !h.mimic) continue;
      HandDof& d = m.dofs_[h.dof];
      if (h.multiplier == 0.0) {
        if (h.offset < h.lower || h.offset > h.upper)
          fail(src, "joint '" + h.name + "': its <mimic> holds it at its offset, outside its limits");
        continue;
      }
      double lo = (h.lower - h.offset) / h.multiplier;
      double hi = (h.upper - h.offset) / h.multiplier;
      if (lo > hi) std::swap(lo, hi);
      if (d.upper > kRoom && lo <= kRoom && std::abs(hi) <= kRoom) continue;  // holds it open: ignored
      d.lower = std::max(d.lower, lo);
      d.upper = std::min(d.upper, hi);
      // Tolerate rounding in limits written as decimals (J1 = 2 x J0 with both in radians).
      if (d.lower > d.upper + 1e-12) {
        std::ostringstream o;
        o << "DoF '" << d.name << "': no value keeps every joint it drives inside its limits "
          << "(joint '" << h.name << "' allows DoF values " << lo << " .. " << hi << ")";
        fail(src, o.str());
      }
      d.upper = std::max(d.upper, d.lower);
    }
    const bool any_closes =
        std::any_of(m.dofs_.begin(), m.dofs_.end(), [&](const HandDof& d) { return d.upper > kRoom; });
    if (!any_closes)
      fail(src, "no DoF can close: q = 0 is open and +q closes, and no actuated joint has room above 0 (a URDF "
                "whose joints close with -q or open elsewhere needs a hand file: docs/hands.md, joints.NAME.close, open)");
  }

  void find_frames() {
    m.gcp_ = m.link_index("gcp");
    m.tcp_ = m.link_index("tcp");
    if (m.gcp_ < 0)
      fail(src, "no 'gcp' link: a hand model needs a grasp centre point frame named 'gcp' "
                "(a fixed link whose z axis is the approach direction); a URDF written to other conventions "
                "names its grasp frame in a hand file instead (load_hand(urdf, config=FILE.toml), "
                "--hand-config FILE.toml on the command line: docs/hands.md)");
  }

  HandModel build(const urdf::ModelInterface& model) {
    m.name_ = model.getName();
    if (!model.getRoot()) fail(src, "no root link");
    add_tree(*model.getRoot());
    resolve_mimics(model);
    narrow_dof_limits();
    find_frames();
    return std::move(m);
  }
};

HandModel HandModel::from_urdf_string(const std::string& xml, const std::string& source,
                                      const std::string& mesh_dir) {
  XmlScan scan = scan_xml(xml, source);
  auto model = parse(xml, source);
  return HandModelBuilder(source, std::move(scan.joint_order), mesh_dir).build(*model);
}

HandModel HandModel::from_urdf_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "no such URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return from_urdf_string(text.str(), path, fs::absolute(fs::path(path)).parent_path().string());
}

}  // namespace matgrasp
