// Hardened glTF 2.0 loader (gltf.hpp): our own file read, a JSON pre-pass (depth, duplicate keys,
// index sanity, KHR_animation_pointer channels taken out, buffers, required extensions), tinygltf
// 2.7.0 sandboxed, then full validation of everything animation sampling touches. This file runs
// the steps in order (each step has its own file, see gltf_loader.hpp) and holds the public entry
// points.
#include <cstddef>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

#include "gltf_glb.hpp"
#include "gltf_loader.hpp"
#include "pathrail/importers/file_read.hpp"

namespace pathrail {

namespace gltf_loader {

namespace {

std::string first_line(const std::string& s) {
  std::string out = s.substr(0, s.find('\n'));
  while (!out.empty() && (out.back() == '\r' || out.back() == ' ')) out.pop_back();
  return out;
}

// The document's JSON (of a .gltf, or a GLB's JSON chunk), checked before tinygltf sees it.
struct CheckedJson {
  bool binary = false;
  std::string_view bin;  // the GLB's BIN chunk
  bool has_bin = false;
  json doc;
  Prepass pre;
};

// Axes, size, container, SAX pre-pass, DOM, then the pre-pass on the DOM (indices, animations,
// buffers, required extensions).
Status check_json(std::string_view bytes, const GltfReadOptions& options, CheckedJson* out, ImportReport* report) {
  if (Status s = check_gltf_axes(options.up_axis, options.unit_scale); !s) return s;
  if (bytes.size() > options.max_file_bytes || bytes.size() >= std::numeric_limits<unsigned int>::max())
    return fail(ErrorCode::kLimitExceeded, "",
                std::to_string(bytes.size()) + " bytes, more than the limit of " + std::to_string(options.max_file_bytes));
  out->binary = gltf_glb::is_glb(bytes);
  std::string_view json_text = bytes;
  if (out->binary)
    if (Status s = gltf_glb::split_glb(bytes, &json_text, &out->bin, &out->has_bin); !s) return s;
  if (Status s = check_structure(json_text, options.max_json_depth); !s) return s;
  out->doc = json::parse(json_text.begin(), json_text.end(), nullptr, /*allow_exceptions=*/false);
  if (out->doc.is_discarded()) return fail(ErrorCode::kParseError, "", "the glTF JSON is not well-formed");
  if (Status s = prepass(&out->doc, &out->pre); !s) return s;
  if (Status s = validate_structure(out->doc, report); !s) return s;
  if (Status s = check_buffers(out->doc, out->binary, out->has_bin, out->bin.size()); !s) return s;
  return check_required_extensions(out->doc, report);
}

// tinygltf on the checked JSON, reading external files through the sandbox only; its warnings go
// to the report, one per line.
Status run_tinygltf(const CheckedJson& checked, const std::string& base_dir, const GltfReadOptions& options,
                    tinygltf::Model* model, ImportReport* report) {
  const std::string text = checked.doc.dump();
  Sandbox box = make_sandbox(base_dir, options);
  if (Status s = check_external_uris(checked.doc, &box, report); !s) return s;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(noop_image_loader, nullptr);
  loader.SetFsCallbacks(sandbox_callbacks(&box));
  std::string err, warn;
  const std::string dir = box.root.empty() ? std::string("/nonexistent-pathrail-sandbox") : box.root.string();
  bool ok = false;
  if (checked.binary) {
    const std::string glb = gltf_glb::make_glb(text, checked.bin, checked.has_bin);
    ok = loader.LoadBinaryFromMemory(model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                     static_cast<unsigned int>(glb.size()), dir);
  } else {
    ok = loader.LoadASCIIFromString(model, &err, &warn, text.data(), static_cast<unsigned int>(text.size()), dir);
  }
  if (!box.limit_error.ok()) return external_limit_error(checked.doc, box);
  if (!ok || !err.empty())
    return fail(ErrorCode::kParseError, "", "tinygltf: " + (err.empty() ? std::string("load failed") : first_line(err)));
  for (std::size_t pos = 0; pos < warn.size();) {
    const std::size_t end = warn.find('\n', pos);
    const std::string line = warn.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!line.empty()) report->warn("tinygltf", line);
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return Status();
}

Result<GltfDocument> read_gltf_impl(std::string_view bytes, const std::string& base_dir, const GltfReadOptions& options,
                                    ImportReport* caller_report) {
  ImportReport report;
  CheckedJson checked;
  if (Status s = check_json(bytes, options, &checked, &report); !s) return s;
  tinygltf::Model model;
  if (Status s = run_tinygltf(checked, base_dir, options, &model, &report); !s) return s;
  GltfDocument doc;
  if (Status s = convert_cameras(model, &doc); !s) return s;
  if (Status s = convert_nodes(model, &doc); !s) return s;
  if (Status s = convert_animations(model, checked.pre, options, &doc, &report); !s) return s;
  document_to_app(options, &doc);
  if (caller_report) {
    caller_report->warnings.insert(caller_report->warnings.end(), report.warnings.begin(), report.warnings.end());
  }
  doc.warnings = std::move(report.warnings);
  return doc;
}

}  // namespace

}  // namespace gltf_loader

const char* gltf_target_path_name(GltfTargetPath path) noexcept {
  switch (path) {
    case GltfTargetPath::kTranslation: return "translation";
    case GltfTargetPath::kRotation: return "rotation";
    case GltfTargetPath::kScale: return "scale";
    case GltfTargetPath::kWeights: return "weights";
    case GltfTargetPath::kCameraProperty: return "pointer";
  }
  return "?";
}

const char* gltf_interpolation_name(GltfInterpolation interpolation) noexcept {
  switch (interpolation) {
    case GltfInterpolation::kStep: return "STEP";
    case GltfInterpolation::kLinear: return "LINEAR";
    case GltfInterpolation::kCubicSpline: return "CUBICSPLINE";
  }
  return "?";
}

const double* GltfSampler::value(std::size_t k) const noexcept {
  const std::size_t element = interpolation == GltfInterpolation::kCubicSpline ? 3 * k + 1 : k;
  return values.data() + element * components;
}

int GltfDocument::find_animation(std::string_view name_or_index) const noexcept {
  int found = -1;
  for (std::size_t i = 0; i < animations.size(); ++i) {
    if (animations[i].name != name_or_index) continue;
    if (found >= 0) return -1;  // a shared name picks none
    found = static_cast<int>(i);
  }
  if (found >= 0) return found;
  if (name_or_index.empty() || name_or_index.size() > 9) return -1;
  std::size_t v = 0;
  for (char c : name_or_index) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  return v < animations.size() ? static_cast<int>(v) : -1;
}

std::vector<std::size_t> GltfDocument::animations_named(std::string_view name) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < animations.size(); ++i)
    if (animations[i].name == name) out.push_back(i);
  return out;
}

Result<GltfDocument> read_gltf_memory(std::string_view bytes, const std::string& base_dir, const GltfReadOptions& options,
                                      ImportReport* report) {
  try {
    return gltf_loader::read_gltf_impl(bytes, base_dir, options, report);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kParseError, "", std::string("glTF import failed: ") + e.what());
  } catch (...) {
    return Status(ErrorCode::kParseError, "", "glTF import failed");
  }
}

Result<GltfDocument> read_gltf_file(const std::string& filename, const GltfReadOptions& options, ImportReport* report) {
  try {
    std::string bytes;
    if (Status s = gltf_loader::read_file(filename, options.max_file_bytes, &bytes); !s) return s;
    std::filesystem::path dir = std::filesystem::path(filename).parent_path();
    if (dir.empty()) dir = ".";
    return read_gltf_memory(bytes, dir.string(), options, report);
  } catch (const std::exception& e) {
    return importers::file_status(ErrorCode::kIoError, filename, e.what());
  } catch (...) {
    return importers::file_status(ErrorCode::kIoError, filename, "cannot read");
  }
}

}  // namespace pathrail
