// Cameras and nodes out of tinygltf's model, validated (gltf_loader.hpp).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "gltf_loader.hpp"

namespace pathrail::gltf_loader {

namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Copies `size` finite numbers from v (when given: empty v keeps the defaults in out).
Status read_vec(const std::vector<double>& v, std::size_t size, const std::string& where, double* out) {
  if (v.empty()) return Status();
  if (v.size() != size)
    return fail(ErrorCode::kWrongType, where, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(v[i])) return fail(ErrorCode::kNotFinite, where, "not finite");
    out[i] = v[i];
  }
  return Status();
}

Status convert_perspective(const tinygltf::PerspectiveCamera& p, const std::string& w, GltfCamera* cam) {
  cam->yfov = p.yfov;
  cam->aspect_ratio = p.aspectRatio;
  cam->znear = p.znear;
  cam->zfar = p.zfar;
  if (!(std::isfinite(p.yfov) && p.yfov > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".perspective.yfov", "must be > 0");
  if (!(std::isfinite(p.znear) && p.znear > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".perspective.znear", "must be > 0");
  if (!(std::isfinite(p.aspectRatio) && p.aspectRatio >= 0.0))
    return fail(ErrorCode::kOutOfRange, w + ".perspective.aspectRatio", "must be > 0");
  if (!(std::isfinite(p.zfar) && (p.zfar == 0.0 || p.zfar > p.znear)))
    return fail(ErrorCode::kOutOfRange, w + ".perspective.zfar", "must be greater than znear");
  return Status();
}

Status convert_orthographic(const tinygltf::OrthographicCamera& o, const std::string& w, GltfCamera* cam) {
  cam->perspective = false;
  cam->xmag = o.xmag;
  cam->ymag = o.ymag;
  cam->znear = o.znear;
  cam->zfar = o.zfar;
  if (!(std::isfinite(o.xmag) && o.xmag != 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.xmag", "must be non-zero");
  if (!(std::isfinite(o.ymag) && o.ymag != 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.ymag", "must be non-zero");
  if (!(std::isfinite(o.znear) && o.znear >= 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.znear", "must be >= 0");
  if (!(std::isfinite(o.zfar) && o.zfar > 0.0 && o.zfar > o.znear))
    return fail(ErrorCode::kOutOfRange, w + ".orthographic.zfar", "must be > 0 and greater than znear");
  return Status();
}

// The node's mesh: it exists; its morph-target count, and the rest weights (node.weights, else
// mesh.weights, else zeros), one per target and finite.
Status convert_mesh_weights(const tinygltf::Model& m, const tinygltf::Node& n, const std::string& w, GltfNode* node) {
  if (static_cast<std::size_t>(n.mesh) >= m.meshes.size())
    return fail(ErrorCode::kOutOfRange, w + ".mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
  const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(n.mesh)];
  node->mesh = n.mesh;
  node->morph_targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
  node->weights.assign(node->morph_targets, 0.0);
  const std::vector<double>& w8 = !n.weights.empty() ? n.weights : mesh.weights;
  if (!w8.empty()) {
    if (w8.size() != node->morph_targets)
      return fail(ErrorCode::kBadCount, w + ".weights",
                  std::to_string(w8.size()) + " weights for " + std::to_string(node->morph_targets) + " morph targets");
    if (!all_finite(w8)) return fail(ErrorCode::kNotFinite, w + ".weights", "not finite");
    node->weights = w8;
  }
  return Status();
}

Status convert_node(const tinygltf::Model& m, std::size_t i, GltfNode* node) {
  const tinygltf::Node& n = m.nodes[i];
  const std::string w = idx("nodes", i);
  node->name = n.name;
  double t[3] = {0, 0, 0}, r[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1}, mat[16];
  if (Status st = read_vec(n.translation, 3, w + ".translation", t); !st) return st;
  if (Status st = read_vec(n.rotation, 4, w + ".rotation", r); !st) return st;
  if (Status st = read_vec(n.scale, 3, w + ".scale", s); !st) return st;
  if (Status st = read_vec(n.matrix, 16, w + ".matrix", mat); !st) return st;
  node->has_matrix = !n.matrix.empty();
  node->rest.position = glm::dvec3(t[0], t[1], t[2]);
  node->rest.rotation = glm::dquat(r[3], r[0], r[1], r[2]);  // glTF x, y, z, w -> glm (w, x, y, z)
  node->rest.scale = glm::dvec3(s[0], s[1], s[2]);
  if (n.camera >= 0 && static_cast<std::size_t>(n.camera) >= m.cameras.size())
    return fail(ErrorCode::kOutOfRange, w + ".camera", "camera " + std::to_string(n.camera) + " does not exist");
  node->camera = n.camera;
  if (n.mesh >= 0) {
    if (Status st = convert_mesh_weights(m, n, w, node); !st) return st;
  }
  for (int c : n.children) {
    if (c < 0 || static_cast<std::size_t>(c) >= m.nodes.size())
      return fail(ErrorCode::kOutOfRange, w + ".children", "node " + std::to_string(c) + " does not exist");
    node->children.push_back(c);
  }
  return Status();
}

}  // namespace

Status convert_cameras(const tinygltf::Model& m, GltfDocument* doc) {
  for (std::size_t i = 0; i < m.cameras.size(); ++i) {
    const tinygltf::Camera& c = m.cameras[i];
    const std::string w = idx("cameras", i);
    GltfCamera cam;
    cam.name = c.name;
    if (c.type == "perspective") {
      if (Status s = convert_perspective(c.perspective, w, &cam); !s) return s;
    } else if (c.type == "orthographic") {
      if (Status s = convert_orthographic(c.orthographic, w, &cam); !s) return s;
    } else {
      return fail(ErrorCode::kUnknownValue, w + ".type", "'" + c.type + "' is not perspective or orthographic");
    }
    doc->cameras.push_back(cam);
  }
  return Status();
}

Status convert_nodes(const tinygltf::Model& m, GltfDocument* doc) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    GltfNode node;
    if (Status s = convert_node(m, i, &node); !s) return s;
    doc->nodes.push_back(std::move(node));
  }
  return Status();
}

}  // namespace pathrail::gltf_loader
