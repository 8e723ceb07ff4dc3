// Mesh import through assimp: every mesh of the scene, node transforms applied, triangles only.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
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

// Polygons become triangle fans.
void add_polygon(RawMesh& raw, const std::vector<std::int64_t>& poly) {
  for (size_t k = 1; k + 1 < poly.size(); ++k) raw.faces.push_back({poly[0], poly[k], poly[k + 1]});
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
    poly.assign(static_cast<size_t>(k), 0);
    for (auto& idx : poly)
      if (!(body >> idx)) throw MeshError("'" + path + "': face " + std::to_string(f) + " is malformed");
    std::getline(body, line);  // per-face colours
    add_polygon(raw, poly);
  }
  return raw;
}

TriangleMesh from_raw(const RawMesh& raw, const MeshOptions& options, const std::string& path) {
  if (raw.vertices.empty() || raw.faces.empty()) throw MeshError("'" + path + "': no triangles in the file");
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
  Assimp::Importer importer;
  // Points and lines are dropped: only triangles describe a solid.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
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
