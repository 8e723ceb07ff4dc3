// Mesh import: own readers for OBJ, OFF, STL and PLY; assimp for the rest (glTF/GLB, COLLADA,
// ...: every mesh of the scene, node transforms applied, triangles only).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp {

namespace {

struct RawMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::int64_t, 3>> faces;
  // Polygons of more than three corners: the first of their faces (a fan) and the corners,
  // re-triangulated once every vertex is known (OBJ may list faces before vertices).
  std::vector<std::pair<size_t, std::vector<std::int64_t>>> polygons;
};

// Three coordinates from a stream. iostream's >> refuses "nan" and "inf", which would read as
// "needs three numbers"; strtod takes them, so a non-finite coordinate is named as such.
// Returns "" on success, else what is wrong.
std::string read_point(std::istream& in, Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    std::string token;
    if (!(in >> token)) return "needs three numbers";
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') return "coordinate '" + token + "' is not a number";
    if (!std::isfinite(value)) return "coordinate '" + token + "' is not finite";
    p[k] = value;
  }
  return "";
}

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Polygons become triangle fans here; concave ones are re-triangulated by ear_clip in
// from_raw, once their vertices are known.
void add_polygon(RawMesh& raw, const std::vector<std::int64_t>& poly) {
  if (poly.size() > 3) raw.polygons.emplace_back(raw.faces.size(), poly);
  for (size_t k = 1; k + 1 < poly.size(); ++k) raw.faces.push_back({poly[0], poly[k], poly[k + 1]});
}

// The triangles of a concave planar polygon by ear clipping in its plane (Newell's normal), in
// the polygon's winding; empty for a convex polygon (its fan is right, and keeps every mesh of
// quads and convex n-gons as it was), a degenerate one, or one crossing itself (no ear left):
// those keep their fan. A fan of a concave polygon covers its notch and its triangles cross
// (an L-shaped OBJ end face: the loader then alpha-wrapped a clean prism of 20 faces into
// 13,644).
std::vector<std::array<std::int64_t, 3>> ear_clip(const std::vector<Vec3>& v, const std::vector<std::int64_t>& poly) {
  const size_t n = poly.size();
  Vec3 normal = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = v[poly[i]];
    const Vec3& b = v[poly[(i + 1) % n]];
    normal += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!(normal.norm() > 0)) return {};
  normal.normalize();
  const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Eigen::Vector2d> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = Eigen::Vector2d(v[poly[i]].dot(u), v[poly[i]].dot(w));
  auto cross = [&](size_t a, size_t b, size_t c) {
    return (p[b] - p[a]).x() * (p[c] - p[a]).y() - (p[b] - p[a]).y() * (p[c] - p[a]).x();
  };
  bool convex = true;
  for (size_t i = 0; i < n && convex; ++i) convex = cross(i, (i + 1) % n, (i + 2) % n) >= 0;
  if (convex) return {};
  std::vector<size_t> left(n);
  for (size_t i = 0; i < n; ++i) left[i] = i;
  std::vector<std::array<std::int64_t, 3>> out;
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const size_t a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
      if (!(cross(a, b, c) > 0)) continue;  // a reflex (or flat) corner is no ear
      bool empty = true;
      for (size_t q : left) {
        if (q == a || q == b || q == c) continue;
        if (cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({poly[a], poly[b], poly[c]});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) return {};
  }
  out.push_back({poly[left[0]], poly[left[1]], poly[left[2]]});
  return out;
}

// OBJ and OFF are read here rather than through assimp, which re-indexes them and so loses
// the file's own topology (coincident but distinct vertices of a closed scan).
RawMesh read_obj(std::istream& in, const std::string& path) {
  RawMesh raw;
  struct FaceIndex { size_t line; std::int64_t index; };  // as written, for messages
  std::vector<FaceIndex> face_lines;
  std::string line, tag;
  std::vector<std::int64_t> poly;
  size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    if (!(ls >> tag)) continue;
    if (tag == "v") {
      Vec3 p;
      const std::string bad = read_point(ls, p);
      if (!bad.empty()) throw MeshError("'" + path + "': line " + std::to_string(line_no) + ": vertex " + bad);
      raw.vertices.push_back(p);
    } else if (tag == "f") {
      poly.clear();
      std::string corner;
      while (ls >> corner) {
        std::int64_t idx = 0;
        try {
          idx = std::stoll(corner.substr(0, corner.find('/')));
        } catch (const std::exception&) {
          throw MeshError("'" + path + "': line " + std::to_string(line_no) + ": bad face index '" + corner + "'");
        }
        // OBJ counts from 1; negative indices count back from the last vertex.
        poly.push_back(idx > 0 ? idx - 1 : static_cast<std::int64_t>(raw.vertices.size()) + idx);
        face_lines.push_back({line_no, idx});
      }
      if (poly.size() < 3)
        throw MeshError("'" + path + "': line " + std::to_string(line_no) + ": a face needs three vertices");
      add_polygon(raw, poly);
    }
  }
  // Indices are checked once all vertices are known (OBJ allows faces before vertices), and
  // reported as the file writes them: counted from 1.
  const auto nv = static_cast<std::int64_t>(raw.vertices.size());
  for (const FaceIndex& fi : face_lines) {
    const std::int64_t zero_based = fi.index > 0 ? fi.index - 1 : -1;
    if (fi.index == 0 || (fi.index > 0 && zero_based >= nv) || (fi.index < 0 && -fi.index > nv))
      throw MeshError("'" + path + "': line " + std::to_string(fi.line) + ": face refers to vertex " +
                      std::to_string(fi.index) + ", but the file has " + std::to_string(nv) +
                      " vertices (OBJ counts from 1)");
  }
  return raw;
}

RawMesh read_off(std::istream& in, const std::string& path) {
  RawMesh raw;
  // Comments (#) may appear anywhere; the header may share its line with the counts.
  std::stringstream body;
  std::string line;
  while (std::getline(in, line)) body << line.substr(0, line.find('#')) << '\n';
  std::string header;
  body >> header;
  if (header.size() < 3 || header.substr(header.size() - 3) != "OFF")
    throw MeshError("'" + path + "': not an OFF file (header '" + header + "')");
  long long nv = -1, nf = -1, ne = 0;
  if (!(body >> nv >> nf >> ne) || nv < 0 || nf < 0)
    throw MeshError("'" + path + "': OFF header needs vertex and face counts");
  const bool colored = header.find('C') != std::string::npos;
  std::getline(body, line);
  for (long long i = 0; i < nv; ++i) {
    if (!std::getline(body, line)) throw MeshError("'" + path + "': file ends inside the vertex list");
    std::istringstream ls(line);
    Vec3 p;
    if (line.find_first_not_of(" \t\r") == std::string::npos) { --i; continue; }
    const std::string bad = read_point(ls, p);
    if (!bad.empty()) throw MeshError("'" + path + "': vertex " + std::to_string(i) + " (counted from 0, as OFF does): " + bad);
    raw.vertices.push_back(p);
  }
  (void)colored;
  std::vector<std::int64_t> poly;
  for (long long f = 0; f < nf; ++f) {
    long long k = 0;
    if (!(body >> k) || k < 3) throw MeshError("'" + path + "': face " + std::to_string(f) + " is malformed");
    // A polygon has at most as many corners as the file has vertices; a larger count is a
    // corrupt file, and trusting it would allocate without bound (found by fuzzing).
    if (k > nv)
      throw MeshError("'" + path + "': face " + std::to_string(f) + " claims " + std::to_string(k) +
                      " corners but the file has " + std::to_string(nv) + " vertices");
    poly.assign(static_cast<size_t>(k), 0);
    for (auto& idx : poly)
      if (!(body >> idx)) throw MeshError("'" + path + "': face " + std::to_string(f) + " is malformed");
    std::getline(body, line);  // per-face colours
    add_polygon(raw, poly);
  }
  return raw;
}

// STL is read here too: the format is simple, and assimp 5.2 leaks on every STL import
// (found by fuzzing under LeakSanitizer). Binary when the size matches 84 + 50 n bytes for the
// count in the header, ASCII when it reads as ASCII ("solid ... facet"), else binary with the
// bytes past its n triangles ignored (some exporters pad the file; other readers accept it). Every triangle comes with its own three vertices; the
// repair welds them.
RawMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  RawMesh raw;
  auto triangle = [&raw](const Vec3& a, const Vec3& b, const Vec3& c) {
    const auto base = static_cast<std::int64_t>(raw.vertices.size());
    raw.vertices.insert(raw.vertices.end(), {a, b, c});
    raw.faces.push_back({base, base + 1, base + 2});
  };
  auto reads_as_ascii = [&bytes] {
    std::istringstream text(bytes.substr(0, 4096));
    std::string first;
    return (text >> first) && first == "solid" && bytes.find("facet") != std::string::npos;
  };
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    const std::uint64_t need = 84 + 50 * static_cast<std::uint64_t>(n);
    if (bytes.size() == need || (n > 0 && bytes.size() > need && !reads_as_ascii())) {
      raw.vertices.reserve(3 * static_cast<size_t>(n));
      for (std::uint32_t t = 0; t < n; ++t) {
        float v[12];
        std::memcpy(v, bytes.data() + 84 + 50 * static_cast<size_t>(t), sizeof v);
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = Vec3(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
        triangle(p[0], p[1], p[2]);
      }
      return raw;
    }
  }
  std::istringstream text(bytes);
  std::string word;
  if (!(text >> word) || word != "solid")
    throw MeshError("'" + path + "': not an STL file (neither binary of the size its header states, nor ASCII 'solid')");
  std::vector<Vec3> corners;
  size_t facet = 0;
  while (text >> word) {
    if (word == "vertex") {
      Vec3 p;
      const std::string bad = read_point(text, p);
      if (!bad.empty()) throw MeshError("'" + path + "': facet " + std::to_string(facet + 1) + ": vertex " + bad);
      corners.push_back(p);
    } else if (word == "endloop") {
      if (corners.size() >= 3)
        for (size_t k = 1; k + 1 < corners.size(); ++k) triangle(corners[0], corners[k], corners[k + 1]);
      corners.clear();
      ++facet;
    }
  }
  return raw;
}

// PLY is read here too: assimp 5.2 spins or allocates on corrupt headers and crashes in its
// post-processing on corrupt binary bodies (both found by fuzzing). ASCII and binary (either
// byte order); the vertex element's x, y, z and the face element's vertex index list are
// used, every other element and property is read past. Counts are checked against the
// file's size before anything is allocated.
struct PlyProperty {
  std::string name;
  int bytes = 0;           // scalar size, or the list items' size
  bool is_float = false;   // of the scalar or list item
  bool is_signed = false;
  bool list = false;
  int count_bytes = 0;     // size of a list's count
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

bool ply_type(const std::string& t, int& bytes, bool& is_float, bool& is_signed) {
  static const struct { const char* name; int bytes; bool f, s; } types[] = {
      {"char", 1, false, true},    {"int8", 1, false, true},    {"uchar", 1, false, false}, {"uint8", 1, false, false},
      {"short", 2, false, true},   {"int16", 2, false, true},   {"ushort", 2, false, false}, {"uint16", 2, false, false},
      {"int", 4, false, true},     {"int32", 4, false, true},   {"uint", 4, false, false},  {"uint32", 4, false, false},
      {"float", 4, true, true},    {"float32", 4, true, true},  {"double", 8, true, true},  {"float64", 8, true, true}};
  for (const auto& x : types)
    if (t == x.name) {
      bytes = x.bytes, is_float = x.f, is_signed = x.s;
      return true;
    }
  return false;
}

RawMesh read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  auto bad = [&](const std::string& why) -> void { throw MeshError("'" + path + "': not a valid PLY file: " + why); };
  // Header.
  size_t at = 0;
  auto next_line = [&](std::string& line) {
    const size_t end = bytes.find('\n', at);
    if (end == std::string::npos) return false;
    line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    return true;
  };
  std::string line;
  if (!next_line(line) || line != "ply") bad("it does not start with 'ply'");
  int format = -1;  // 0 ascii, 1 little endian, 2 big endian
  std::vector<PlyElement> elements;
  bool ended = false;
  for (int lines = 0; !ended; ++lines) {
    if (lines > 10000 || !next_line(line)) bad("no end_header");
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "end_header") {
      ended = true;
    } else if (key == "format") {
      std::string kind;
      ls >> kind;
      format = kind == "ascii" ? 0 : kind == "binary_little_endian" ? 1 : kind == "binary_big_endian" ? 2 : -1;
      if (format < 0) bad("unknown format '" + kind + "'");
    } else if (key == "element") {
      PlyElement e;
      long long count = -1;
      if (!(ls >> e.name >> count) || count < 0) bad("malformed element line '" + line.substr(0, 60) + "'");
      e.count = static_cast<std::uint64_t>(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) bad("a property before any element");
      PlyProperty p;
      std::string type;
      ls >> type;
      if (type == "list") {
        std::string count_type, item_type;
        ls >> count_type >> item_type;
        int cb = 0;
        bool cf = false, cs = false;
        if (!ply_type(count_type, cb, cf, cs) || cf) bad("bad list count type '" + count_type + "'");
        if (!ply_type(item_type, p.bytes, p.is_float, p.is_signed)) bad("unknown property type '" + item_type + "'");
        p.list = true;
        p.count_bytes = cb;
      } else if (!ply_type(type, p.bytes, p.is_float, p.is_signed)) {
        bad("unknown property type '" + type + "'");
      }
      ls >> p.name;
      elements.back().properties.push_back(p);
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      bad("unexpected header line '" + line.substr(0, 60) + "'");
    }
  }
  if (format < 0) bad("no format line");
  // Every element needs at least a byte per property (binary) or two characters (ASCII).
  const std::uint64_t left = bytes.size() - at;
  std::uint64_t minimum = 0;
  for (const auto& e : elements) {
    std::uint64_t per = 0;
    // An element without properties reads nothing per item: its count would loop unbounded
    // (found by fuzzing: 5e17 empty vertices filled the memory).
    if (e.count > 0 && e.properties.empty()) bad("element '" + e.name + "' has no properties");
    for (const auto& p : e.properties) per += format ? (p.list ? p.count_bytes : p.bytes) : 2;
    if (e.count > 0 && per > 0 && e.count > left / per) bad("its header declares more elements than the file holds");
    minimum += e.count * per;
  }
  if (minimum > left) bad("its header declares more elements than the file holds");

  // Body: one value at a time, from text or bytes.
  std::istringstream text(format == 0 ? bytes.substr(at) : std::string());
  auto value = [&](int size, bool is_float, bool is_signed) -> double {
    if (format == 0) {
      std::string token;
      if (!(text >> token)) bad("the file ends inside the data");
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0') bad("'" + token.substr(0, 20) + "' is not a number");
      return v;
    }
    if (at + static_cast<size_t>(size) > bytes.size()) bad("the file ends inside the data");
    unsigned char b[8];
    std::memcpy(b, bytes.data() + at, static_cast<size_t>(size));
    at += static_cast<size_t>(size);
    if (format == 2) std::reverse(b, b + size);  // this machine is little endian (x86-64, arm64)
    if (is_float) {
      if (size == 4) { float f; std::memcpy(&f, b, 4); return f; }
      double d; std::memcpy(&d, b, 8); return d;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, b, static_cast<size_t>(size));
    if (is_signed && size < 8 && (u >> (8 * size - 1)) & 1u) u |= ~std::uint64_t{0} << (8 * size);
    return is_signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
  };
  RawMesh raw;
  std::vector<std::int64_t> poly;
  std::uint64_t vertices = 0;
  for (const auto& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex) vertices = e.count;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Vec3 p = Vec3::Zero();
      for (const auto& prop : e.properties) {
        if (prop.list) {
          const double n = value(prop.count_bytes, false, false);
          if (!(n >= 0) || n != std::floor(n) || n > static_cast<double>(std::max<std::uint64_t>(vertices, 3))) {
            std::ostringstream what;  // n may be any double here (an ASCII token): no cast to an integer
            what << "a list of " << n << " items in element '" << e.name << "'";
            bad(what.str());
          }
          const auto k = static_cast<size_t>(n);
          const bool indices = is_face && (prop.name == "vertex_indices" || prop.name == "vertex_index");
          if (indices) poly.assign(k, 0);
          if (indices && prop.is_float) bad("vertex indices of element 'face' must be integers");
          for (size_t j = 0; j < k; ++j) {
            const double v = value(prop.bytes, prop.is_float, prop.is_signed);
            // An ASCII token can hold any number: out of range, it is no index (and casting
            // it would be undefined behaviour, found by fuzzing under UBSan).
            if (indices && !(std::abs(v) < 2147483648.0)) bad("face " + std::to_string(i) + " has an index out of range");
            if (indices) poly[j] = static_cast<std::int64_t>(v);
          }
          if (indices) {
            if (k < 3) bad("face " + std::to_string(i) + " has fewer than 3 corners");
            add_polygon(raw, poly);
          }
        } else {
          const double v = value(prop.bytes, prop.is_float, prop.is_signed);
          if (is_vertex && (prop.name == "x" || prop.name == "y" || prop.name == "z")) {
            if (!std::isfinite(v)) bad("vertex " + std::to_string(i) + " is not finite");
            p[prop.name[0] - 'x'] = v;
          }
        }
      }
      if (is_vertex) raw.vertices.push_back(p);
    }
  }
  return raw;
}

TriangleMesh from_raw(RawMesh raw, const MeshOptions& options, const std::string& path) {
  if (raw.vertices.empty() || raw.faces.empty()) throw MeshError("'" + path + "': no triangles in the file");
  const auto nv = static_cast<std::int64_t>(raw.vertices.size());
  for (const auto& [first, poly] : raw.polygons) {
    // out-of-range corners are make_mesh's to name
    if (std::any_of(poly.begin(), poly.end(), [&](std::int64_t i) { return i < 0 || i >= nv; })) continue;
    const auto triangles = ear_clip(raw.vertices, poly);
    if (triangles.size() == poly.size() - 2) std::copy(triangles.begin(), triangles.end(), raw.faces.begin() + static_cast<std::ptrdiff_t>(first));
  }
  Points v(static_cast<Eigen::Index>(raw.vertices.size()), 3);
  for (size_t i = 0; i < raw.vertices.size(); ++i) v.row(i) = raw.vertices[i].transpose();
  LongFaces f(static_cast<Eigen::Index>(raw.faces.size()), 3);
  for (size_t i = 0; i < raw.faces.size(); ++i) f.row(i) << raw.faces[i][0], raw.faces[i][1], raw.faces[i][2];
  return make_mesh(v, f, options, path);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const MeshOptions& options) {
  {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw MeshError("'" + path + "': is a folder, not a mesh file (give a file such as mug.obj)");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshError("'" + path + "': file does not exist or cannot be read");
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw MeshError("'" + path + "': file is empty");
  }
  const std::string ext = lower_extension(path);
  if (ext == "obj" || ext == "off") {
    std::ifstream in(path);
    return from_raw(ext == "obj" ? read_obj(in, path) : read_off(in, path), options, path);
  }
  if (ext == "stl") return from_raw(read_stl(path), options, path);
  if (ext == "ply") return from_raw(read_ply(path), options, path);
  Assimp::Importer importer;
  // Points and lines are dropped: only triangles describe a solid.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // The object's frame is the file's coordinates, as for every other format: assimp would turn a
  // COLLADA Z_UP file about x into its own Y-up (the grasps then not in the file's frame). The
  // hand meshes do the same (hand_mesh.cpp).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_SortByPType |
                aiProcess_PreTransformVertices);
  if (!scene) {
    throw MeshError("'" + path + "': cannot import (unknown format or corrupt file): " +
                    importer.GetErrorString());
  }
  size_t nv = 0, nf = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    nv += scene->mMeshes[i]->mNumVertices;
    nf += scene->mMeshes[i]->mNumFaces;
  }
  if (nv == 0 || nf == 0) throw MeshError("'" + path + "': no triangles in the file");

  Points v(static_cast<Eigen::Index>(nv), 3);
  LongFaces f(static_cast<Eigen::Index>(nf), 3);
  Eigen::Index vi = 0, fi = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    const Eigen::Index base = vi;
    for (unsigned k = 0; k < mesh->mNumVertices; ++k, ++vi)
      v.row(vi) << mesh->mVertices[k].x, mesh->mVertices[k].y, mesh->mVertices[k].z;
    for (unsigned k = 0; k < mesh->mNumFaces; ++k) {
      const aiFace& face = mesh->mFaces[k];
      if (face.mNumIndices != 3) continue;
      f.row(fi++) << base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2];
    }
  }
  f.conservativeResize(fi, 3);
  return make_mesh(v, f, options, path);
}

}  // namespace matgrasp
