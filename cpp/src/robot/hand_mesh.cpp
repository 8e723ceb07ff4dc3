// Collision meshes of hand links -> convex hull shapes (qhull), resolved and checked.
#include "robot/hand_mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "grasp/qhull_hull.hpp"
#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp::detail {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& link, const std::string& what) {
  throw std::invalid_argument(source + ": link '" + link + "': " + what);
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The vertices of a mesh file as URDF readers take them: OBJ, OFF, STL and PLY through the
// object mesh readers; anything else through assimp with COLLADA's <up_axis> ignored, since a
// URDF mesh is in its link's frame as authored (assimp would turn a Z_UP file to Y up; ROS
// tools keep the authored axes; a <unit> scale is applied).
Points mesh_vertices(const std::string& file) {
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".ply") {
    MeshOptions o;
    // A link mesh is read as it is: only its vertices matter, for the hull.
    o.allow_open = true;
    o.repair = MeshRepair::off;
    o.fix_orientation = false;
    return load_mesh(file, o).vertices;
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (!scene) throw std::invalid_argument("'" + file + "': cannot import (unknown format or corrupt file): " +
                                          importer.GetErrorString());
  std::vector<Vec3> v;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (m->mNumFaces == 0) continue;
    for (unsigned k = 0; k < m->mNumVertices; ++k) v.emplace_back(m->mVertices[k].x, m->mVertices[k].y, m->mVertices[k].z);
  }
  if (v.empty()) throw std::invalid_argument("'" + file + "': no triangles in the file");
  Points out(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  return out;
}

}  // namespace

std::string resolve_mesh_file(const std::string& filename, const std::string& mesh_dir,
                              const std::string& source, const std::string& link) {
  if (filename.empty()) fail(source, link, "collision <mesh> with no filename");
  if (starts_with(filename, "package://"))
    fail(source, link, "collision mesh '" + filename +
                           "' is a package:// path the loader was not told where to find: give the "
                           "folder that holds the package (matgrasp.load_hand(urdf, package_dirs=[...]), "
                           "--package-dirs DIR on the command line, or $ROS_PACKAGE_PATH)");
  std::string path = starts_with(filename, "file://") ? filename.substr(7) : filename;
  fs::path p(path);
  if (p.is_relative()) p = (mesh_dir.empty() ? fs::current_path() : fs::path(mesh_dir)) / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    fail(source, link, "collision mesh file '" + p.string() + "' does not exist" +
                           (p.string() == filename ? "" : " (the URDF says '" + filename + "')"));
  return p.lexically_normal().string();
}

void load_mesh_shape(const std::string& file, const Vec3& scale, const std::string& source,
                     const std::string& link, CollisionShape& shape) {
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    fail(source, link, "mesh '" + file + "': scale must be finite and non-zero");
  Points v;
  try {
    v = mesh_vertices(file);
  } catch (const std::exception& e) {
    fail(source, link, std::string("collision mesh: ") + e.what());
  }
  v.array().rowwise() *= scale.transpose().array();
  const HullTriangles hull = qhull_triangles(v.data(), static_cast<int>(v.rows()));
  if (hull.status != HullStatus::Ok || hull.triangles.empty())
    fail(source, link, "collision mesh '" + file + "' spans no volume (its convex hull is " +
                           (hull.status == HullStatus::Flat ? "flat" : "not computable: " + hull.message) + ")");
  // Keep only the hull's vertices, renumbered in first-use order.
  std::vector<int> index(static_cast<size_t>(v.rows()), -1);
  std::vector<int> kept;
  shape.faces.resize(static_cast<Eigen::Index>(hull.triangles.size()), 3);
  for (size_t f = 0; f < hull.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      int& i = index[static_cast<size_t>(hull.triangles[f][k])];
      if (i < 0) {
        i = static_cast<int>(kept.size());
        kept.push_back(hull.triangles[f][k]);
      }
      shape.faces(static_cast<Eigen::Index>(f), k) = i;
    }
  shape.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i) shape.vertices.row(static_cast<Eigen::Index>(i)) = v.row(kept[i]);
  shape.type = ShapeType::Mesh;
  shape.size = (shape.vertices.colwise().maxCoeff() - shape.vertices.colwise().minCoeff()).transpose();
  shape.mesh_file = file;
  shape.mesh_scale = scale;
}

}  // namespace matgrasp::detail
