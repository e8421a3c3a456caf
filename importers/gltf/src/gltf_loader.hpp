// Private to pathrail::gltf's loader (read_gltf_memory, read_gltf_file): small helpers and the steps
// of a load, one file per step, in the order gltf_load.cpp runs them:
//   gltf_sandbox.cpp             files: the importers' reader in glTF's words, and the file-system
//                                callbacks that keep tinygltf inside the asset's folder
//   gltf_prepass.cpp             the JSON before tinygltf sees it: depth and duplicate keys, index
//                                fields, KHR_animation_pointer channels taken out, buffers, required
//                                extensions
//   gltf_glb.cpp                 the GLB container (gltf_glb.hpp, shared with the exporter)
//   gltf_accessors.cpp           accessor data, checked and decoded
//   gltf_convert_nodes.cpp       cameras and nodes
//   gltf_convert_animations.cpp  animations: channels, then samplers
//   gltf_frame.cpp               glTF frame -> application frame
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "pathrail/gltf.hpp"
#include "pathrail/import.hpp"

namespace pathrail::gltf_loader {

using nlohmann::json;

// ----- small helpers -----------------------------------------------------------------------------

inline Status fail(ErrorCode code, std::string location, std::string message) {
  return Status(code, std::move(location), std::move(message));
}

/// "array[i]", the glTF style of locations.
inline std::string idx(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

inline bool checked_add(std::uint64_t a, std::uint64_t b, std::uint64_t* out) { return !__builtin_add_overflow(a, b, out); }
inline bool checked_mul(std::uint64_t a, std::uint64_t b, std::uint64_t* out) { return !__builtin_mul_overflow(a, b, out); }

// ----- files and the sandbox (gltf_sandbox.cpp) --------------------------------------------------

/// Reads a whole regular file of at most `cap` bytes with the importers' shared reader; errors are
/// in glTF's words, located at the file (pathrail/import.hpp).
Status read_file(const std::string& filename, std::size_t cap, std::string* out);

/// What tinygltf may read (2.7.0 has no URI callbacks; the file-system callbacks are its only way
/// to files).
struct Sandbox {
  std::filesystem::path root;  // canonical asset folder; empty = refuse every file
  std::size_t max_bytes = 0;        // each file
  std::size_t max_total_bytes = 0;  // every file read, plus the data: URIs (check_external_uris)
  std::size_t total_read = 0;
  // Image files (as tinygltf names them): never read; tinygltf gets a placeholder byte.
  std::set<std::string> unread;
  // The first file refused for its size (tinygltf would report it as a plain load failure).
  Status limit_error;
  std::string limit_file;  // as tinygltf asked for it
};

/// A sandbox at the canonical form of `base_dir` (refusing every file when external files are not
/// allowed, base_dir is empty or it cannot be resolved).
Sandbox make_sandbox(const std::string& base_dir, const GltfReadOptions& options);

/// Callbacks that let tinygltf read only regular files inside box->root (resolving symlinks, no
/// `..`), at most box->max_bytes each, and write nothing.
tinygltf::FsCallbacks sandbox_callbacks(Sandbox* box);

/// Images are never decoded: the image keeps its uri/bufferView and no pixels.
bool noop_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                       void*);

/// Every buffer's and image's uri before tinygltf reads anything, each error or warning at its
/// object ("buffers[1].uri: file not found: x.bin"): a buffer's file must be a regular file in the
/// sandbox, of at most box->max_bytes and exactly its byteLength; images are never read (a bad
/// one is a warning; box->unread gets them); the decoded data: URIs and the buffer files together
/// at most box->max_total_bytes (a file named by two buffers counts twice: tinygltf reads it twice).
Status check_external_uris(const json& doc, Sandbox* box, ImportReport* report);

/// An external file over max_external_bytes, located at the buffer or image whose uri names it.
Status external_limit_error(const json& doc, const Sandbox& box);

// ----- the JSON pre-pass (gltf_prepass.cpp) ------------------------------------------------------

/// The importers' SAX pre-pass with glTF-style locations ("nodes[0].name"): nesting deeper than
/// max_depth is kLimitExceeded, a key repeated in one object kDuplicateName. Syntax errors are left
/// to the DOM parse that follows.
Status check_structure(std::string_view text, int max_depth);

/// A channel without a target node (KHR_animation_pointer, or malformed), kept out of tinygltf.
struct PointerChannel {
  std::size_t animation = 0;
  std::size_t file_index = 0;
  json channel;
};

struct Prepass {
  std::vector<PointerChannel> pointer_channels;
  // Per animation: original channel index of each channel tinygltf will see, in order.
  std::vector<std::vector<std::size_t>> kept_channels;
  std::vector<std::size_t> channel_counts, sampler_counts;
};

/// Checks the index fields tinygltf would cast blindly and the animations' shape, and takes every
/// channel without a target node out of `doc` (into out->pointer_channels).
Status prepass(json* doc, Prepass* out);

/// Bytes that base64 `payload` decodes to, from its length; *valid when it is well-formed.
std::size_t base64_decoded_size(std::string_view payload, bool* valid);

/// The document's structure (gltf_validate.cpp): asset.version 2.x and asset.minVersion at most
/// 2.0; nodes forming disjoint strict trees (children exist, no node its own child or ancestor,
/// none with two parents); scenes naming existing root nodes once; every accessor's min/max one
/// finite number per component with min <= max; cameras per 3.10 (a SHOULD is a warning); a
/// repeated animation name is a warning.
Status validate_structure(const json& doc, ImportReport* report);

/// Buffers and the references into them, checked before tinygltf so each error names its object.
Status check_buffers(const json& doc, bool binary, bool has_bin, std::size_t bin_size);

/// extensionsRequired: KHR_animation_pointer is supported; extensions that only touch meshes,
/// materials, textures or lights are accepted with a warning; anything else is kUnsupported.
Status check_required_extensions(const json& doc, ImportReport* report);

// ----- accessors (gltf_accessors.cpp) ------------------------------------------------------------

struct AccessorRule {
  int type;                    // TINYGLTF_TYPE_*
  bool allow_normalized_ints;  // byte/ubyte/short/ushort with normalized = true
  bool allow_plain_ints;       // non-normalized ints converted to float (pointer float data)
};

/// Reads accessor `index` (referenced from `where`) into `out` as doubles, after checking every
/// index, extent (overflow-checked), alignment and format rule. *count gets the element count.
Status read_accessor(const tinygltf::Model& m, int index, const std::string& where, const AccessorRule& rule,
                     std::size_t max_elements, std::vector<double>* out, std::size_t* count,
                     const tinygltf::Accessor** accessor_out = nullptr);

// ----- conversion (gltf_convert_nodes.cpp, gltf_convert_animations.cpp, gltf_frame.cpp) ----------

/// Cameras, validated (3.10).
Status convert_cameras(const tinygltf::Model& m, GltfDocument* doc);
/// Nodes: rest TRS, camera and mesh references, morph weights, children (after the cameras).
Status convert_nodes(const tinygltf::Model& m, GltfDocument* doc);
/// Animations: tinygltf's node channels and the pre-pass's pointer channels merged in file order,
/// validated, and every sampler read (after the nodes and cameras).
Status convert_animations(const tinygltf::Model& m, const Prepass& pre, const GltfReadOptions& options,
                          GltfDocument* doc, ImportReport* report);
/// The validated document, in glTF's frame, into the application's (options.up_axis, unit_scale).
void document_to_app(const GltfReadOptions& options, GltfDocument* doc);

}  // namespace pathrail::gltf_loader
