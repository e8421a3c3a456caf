// The glTF JSON before tinygltf parses it (gltf_loader.hpp): one SAX pass (depth, duplicate keys),
// then on the DOM the fields tinygltf would take on trust: index fields, the animations' shape
// (KHR_animation_pointer channels taken out, to be read by the loader), buffers and the
// references into them, and the required extensions.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gltf_loader.hpp"
#include "pathrail/importers/sax_prepass.hpp"

namespace pathrail::gltf_loader {

namespace {

// ----- the SAX pass's dialect: glTF-style locations ----------------------------------------------

std::string member_location(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
std::string element_location(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}
std::string too_deep(int max_depth) {
  return "JSON nested deeper than " + std::to_string(max_depth) + " levels of arrays and objects";
}
std::string duplicate_key(const std::string& key) { return "duplicate key \"" + key + "\" (JSON keeps only one)"; }

const importers::SaxDialect kDialect = {member_location, element_location, too_deep, duplicate_key,
                                        /*report_syntax_errors=*/false};

// ----- index fields and animations ---------------------------------------------------------------

bool is_index(const json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() < (std::uint64_t{1} << 31);
  if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    return i >= 0 && i < (std::int64_t{1} << 31);
  }
  return false;
}

// tinygltf casts indices with static_cast<int> (2^32 becomes 0) and drops malformed channels with
// only an `err`; so the fields animation data depends on are checked here first.
Status check_index_field(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) return Status();
  const auto it = obj.find(key);
  if (it == obj.end()) return Status();
  if (!is_index(*it)) return fail(ErrorCode::kWrongType, where + "." + key, "expected an index (integer in 0 .. 2^31-1)");
  return Status();
}

// The index fields `keys` of every element of the top-level array `array`.
Status check_array_indices(const json& doc, const char* array, std::initializer_list<const char*> keys) {
  const auto it = doc.find(array);
  if (it == doc.end()) return Status();
  if (!it->is_array()) return fail(ErrorCode::kWrongType, array, "expected an array");
  for (std::size_t i = 0; i < it->size(); ++i)
    for (const char* k : keys)
      if (Status s = check_index_field((*it)[i], k, idx(array, i)); !s) return s;
  return Status();
}

// accessor.sparse as tinygltf 2.7.0 reads it: it only parses the object (the substitutions are
// applied and checked by the loader, gltf_accessors.cpp), but it reads count, the two bufferViews,
// the byteOffsets and the componentType with static_cast<int> (2^32 + 1 becomes 1) and fails
// with an unlocated message when one is missing. So: an object; count, indices.bufferView,
// indices.componentType and values.bufferView present; every one of those fields and the
// optional byteOffsets an integer in 0 .. 2^31-1.
Status check_sparse(const json& accessor, const std::string& aw) {
  if (!accessor.is_object()) return Status();
  const auto it = accessor.find("sparse");
  if (it == accessor.end()) return Status();
  const std::string sw = aw + ".sparse";
  if (!it->is_object()) return fail(ErrorCode::kWrongType, sw, "expected an object");
  const auto integer = [](const json& obj, const char* key, const std::string& where, bool required) {
    if (!obj.contains(key))
      return required ? fail(ErrorCode::kMissingField, where + "." + key, "missing") : Status();
    if (!is_index(obj[key])) return fail(ErrorCode::kWrongType, where + "." + key, "expected an integer in 0 .. 2^31-1");
    return Status();
  };
  if (Status s = integer(*it, "count", sw, true); !s) return s;
  for (const char* part : {"indices", "values"}) {
    const std::string pw = sw + "." + part;
    const auto p = it->find(part);
    if (p == it->end()) return fail(ErrorCode::kMissingField, pw, "missing");
    if (!p->is_object()) return fail(ErrorCode::kWrongType, pw, "expected an object");
    if (!p->contains("bufferView")) return fail(ErrorCode::kMissingField, pw + ".bufferView", "missing");
    if (Status s = check_index_field(*p, "bufferView", pw); !s) return s;
    if (Status s = integer(*p, "byteOffset", pw, false); !s) return s;
    if (std::string(part) == "indices")
      if (Status s = integer(*p, "componentType", pw, true); !s) return s;
  }
  return Status();
}

Status check_accessors_sparse(const json& doc) {
  const auto it = doc.find("accessors");
  if (it == doc.end() || !it->is_array()) return Status();  // check_array_indices reports a non-array
  for (std::size_t i = 0; i < it->size(); ++i)
    if (Status s = check_sparse((*it)[i], idx("accessors", i)); !s) return s;
  return Status();
}

// Every sampler of an animation: an object with index fields input and output, and a string
// interpolation when given.
Status check_samplers(const json& samplers, const std::string& where) {
  for (std::size_t s = 0; s < samplers.size(); ++s) {
    const std::string sw = where + "." + idx("samplers", s);
    const json& sampler = samplers[s];
    if (!sampler.is_object()) return fail(ErrorCode::kWrongType, sw, "expected an object");
    for (const char* k : {"input", "output"}) {
      if (!sampler.contains(k)) return fail(ErrorCode::kMissingField, sw + "." + k, "missing");
      if (Status st = check_index_field(sampler, k, sw); !st) return st;
    }
    if (sampler.contains("interpolation") && !sampler["interpolation"].is_string())
      return fail(ErrorCode::kWrongType, sw + ".interpolation", "expected a string");
  }
  return Status();
}

// Checks every channel of animation `a`; the channels with a target node are kept in *channels
// for tinygltf, the others go to out->pointer_channels.
Status split_channels(std::size_t a, const std::string& where, json* channels, Prepass* out) {
  std::vector<std::size_t> kept;
  json remaining = json::array();
  for (std::size_t c = 0; c < channels->size(); ++c) {
    const std::string cw = where + "." + idx("channels", c);
    json& channel = (*channels)[c];
    if (!channel.is_object()) return fail(ErrorCode::kWrongType, cw, "expected an object");
    if (!channel.contains("sampler")) return fail(ErrorCode::kMissingField, cw + ".sampler", "missing");
    if (Status st = check_index_field(channel, "sampler", cw); !st) return st;
    const auto target = channel.find("target");
    if (target == channel.end() || !target->is_object()) return fail(ErrorCode::kMissingField, cw + ".target", "missing");
    if (!target->contains("path") || !(*target)["path"].is_string())
      return fail(ErrorCode::kMissingField, cw + ".target.path", "missing");
    if (!target->contains("node")) {
      out->pointer_channels.push_back({a, c, channel});
      continue;
    }
    if (Status st = check_index_field(*target, "node", cw + ".target"); !st) return st;
    kept.push_back(c);
    remaining.push_back(std::move(channel));
  }
  out->channel_counts.push_back(channels->size());
  // tinygltf sees only the node channels; the pointer channels are merged back in file order.
  *channels = std::move(remaining);
  out->kept_channels.push_back(std::move(kept));
  return Status();
}

// ----- buffers -----------------------------------------------------------------------------------


// A data: URI of an allowed media type, base64, decoding to exactly `length` bytes.
Status check_data_uri(const std::string& uri, std::uint64_t length, const std::string& w) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return fail(ErrorCode::kParseError, w + ".uri", "a data: URI needs a comma before its data");
  std::string header = uri.substr(5, comma - 5);
  const bool base64 = header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0;
  if (base64) header.resize(header.size() - 7);
  if (header != "application/octet-stream" && header != "application/gltf-buffer")
    return fail(ErrorCode::kUnsupported, w + ".uri",
                "media type '" + header + "' is not application/octet-stream or application/gltf-buffer");
  if (!base64) return fail(ErrorCode::kUnsupported, w + ".uri", "only base64 data: URIs are supported");
  bool valid = false;
  const std::size_t decoded = base64_decoded_size(std::string_view(uri).substr(comma + 1), &valid);
  if (!valid) return fail(ErrorCode::kParseError, w + ".uri", "the data is not valid base64");
  if (decoded != length)
    return fail(ErrorCode::kBadCount, w + ".byteLength",
                "byteLength " + std::to_string(length) + " but the data: URI decodes to " + std::to_string(decoded) +
                    " bytes");
  return Status();
}

// Buffer i: byteLength an integer >= 1; without a uri, the GLB BIN chunk holding buffer 0
// (byteLength up to 3 bytes below the padded chunk, spec 4.4.3.3); a data: URI checked from the
// text's length, so a huge declared size never allocates; an external file is the sandbox's.
Status check_buffer(const json& b, std::size_t i, bool binary, bool has_bin, std::size_t bin_size) {
  const std::string w = idx("buffers", i);
  if (!b.is_object()) return fail(ErrorCode::kWrongType, w, "expected an object");
  const auto length_it = b.find("byteLength");
  if (length_it == b.end()) return fail(ErrorCode::kMissingField, w + ".byteLength", "missing");
  if (!length_it->is_number_integer() || (!length_it->is_number_unsigned() && length_it->get<std::int64_t>() < 0))
    return fail(ErrorCode::kWrongType, w + ".byteLength", "expected a non-negative integer");
  const std::uint64_t length = length_it->get<std::uint64_t>();
  const auto uri_it = b.find("uri");
  if (uri_it == b.end()) {
    if (!binary || i != 0)
      return fail(ErrorCode::kMissingField, w + ".uri", "only buffer 0 of a GLB may omit its uri (the BIN chunk)");
    if (!has_bin) return fail(ErrorCode::kMissingField, w + ".uri", "no uri and the GLB has no BIN chunk");
    if (length > bin_size || length + 3 < bin_size || length == 0)
      return fail(ErrorCode::kBadCount, w + ".byteLength",
                  "byteLength " + std::to_string(length) + " but the BIN chunk has " + std::to_string(bin_size) +
                      " bytes (it may be at most 3 bytes of padding shorter)");
    return Status();
  }
  if (!uri_it->is_string()) return fail(ErrorCode::kWrongType, w + ".uri", "expected a string");
  if (length == 0) return fail(ErrorCode::kOutOfRange, w + ".byteLength", "must be at least 1");
  const std::string& uri = uri_it->get_ref<const std::string&>();
  if (uri.rfind("data:", 0) != 0) return Status();  // an external file: the sandbox decides
  return check_data_uri(uri, length, w);
}

// accessor.bufferView and bufferView.buffer in range.
Status check_buffer_references(const json& doc, std::size_t buffer_count) {
  std::size_t view_count = 0;
  if (const auto views = doc.find("bufferViews"); views != doc.end() && views->is_array()) {
    view_count = views->size();
    for (std::size_t i = 0; i < views->size(); ++i) {
      const json& v = (*views)[i];
      if (v.is_object() && v.contains("buffer") && v["buffer"].is_number_integer() &&
          v["buffer"].get<std::uint64_t>() >= buffer_count)
        return fail(ErrorCode::kOutOfRange, idx("bufferViews", i) + ".buffer",
                    "buffer " + v["buffer"].dump() + " does not exist (" + std::to_string(buffer_count) + " buffers)");
    }
  }
  if (const auto accessors = doc.find("accessors"); accessors != doc.end() && accessors->is_array()) {
    for (std::size_t i = 0; i < accessors->size(); ++i) {
      const json& a = (*accessors)[i];
      if (a.is_object() && a.contains("bufferView") && a["bufferView"].is_number_integer() &&
          a["bufferView"].get<std::uint64_t>() >= view_count)
        return fail(ErrorCode::kOutOfRange, idx("accessors", i) + ".bufferView",
                    "bufferView " + a["bufferView"].dump() + " does not exist (" + std::to_string(view_count) +
                        " bufferViews)");
      if (!a.is_object() || !a.contains("sparse")) continue;
      for (const char* part : {"indices", "values"}) {  // shapes checked by the pre-pass
        const json& v = a["sparse"][part]["bufferView"];
        if (v.get<std::uint64_t>() >= view_count)
          return fail(ErrorCode::kOutOfRange, idx("accessors", i) + ".sparse." + part + ".bufferView",
                      "bufferView " + v.dump() + " does not exist (" + std::to_string(view_count) + " bufferViews)");
      }
    }
  }
  return Status();
}

bool harmless_extension(const std::string& name) {
  static const char* const kHarmless[] = {
      "KHR_mesh_quantization", "KHR_texture_transform", "KHR_texture_basisu", "KHR_draco_mesh_compression",
      "KHR_lights_punctual", "KHR_materials_variants", "KHR_xmp_json_ld", "EXT_texture_webp", "EXT_texture_avif",
      "KHR_materials_"};
  for (const char* h : kHarmless)
    if (name == h || (std::string(h).back() == '_' && name.rfind(h, 0) == 0)) return true;
  return false;
}

}  // namespace

// Bytes that base64 `payload` decodes to, from its length; *valid when it is well-formed.
std::size_t base64_decoded_size(std::string_view payload, bool* valid) {
  std::size_t n = payload.size();
  std::size_t padding = 0;
  while (n > 0 && payload[n - 1] == '=' && padding < 2) {
    --n;
    ++padding;
  }
  *valid = n % 4 != 1 && (padding == 0 || (n + padding) % 4 == 0);
  for (std::size_t i = 0; i < n && *valid; ++i) {
    const char c = payload[i];
    *valid = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
  }
  return n / 4 * 3 + (n % 4 == 2 ? 1 : n % 4 == 3 ? 2 : 0);
}

Status check_structure(std::string_view text, int max_depth) {
  importers::SaxLimits limits;
  limits.max_depth = max_depth;
  return importers::sax_prepass(text, limits, kDialect);
}

Status prepass(json* doc, Prepass* out) {
  if (!doc->is_object()) return fail(ErrorCode::kWrongType, "", "the glTF JSON is not an object");
  if (Status s = check_array_indices(*doc, "accessors", {"bufferView"}); !s) return s;
  if (Status s = check_accessors_sparse(*doc); !s) return s;
  if (Status s = check_array_indices(*doc, "bufferViews", {"buffer"}); !s) return s;
  if (Status s = check_array_indices(*doc, "nodes", {"camera", "mesh", "skin"}); !s) return s;

  const auto anims = doc->find("animations");
  if (anims == doc->end()) return Status();
  if (!anims->is_array()) return fail(ErrorCode::kWrongType, "animations", "expected an array");
  for (std::size_t a = 0; a < anims->size(); ++a) {
    json& anim = (*anims)[a];
    const std::string where = idx("animations", a);
    if (!anim.is_object()) return fail(ErrorCode::kWrongType, where, "expected an object");
    auto ch = anim.find("channels");
    auto sm = anim.find("samplers");
    if (ch == anim.end() || !ch->is_array() || ch->empty())
      return fail(ErrorCode::kMissingField, where + ".channels", "an animation needs at least one channel");
    if (sm == anim.end() || !sm->is_array() || sm->empty())
      return fail(ErrorCode::kMissingField, where + ".samplers", "an animation needs at least one sampler");
    if (Status s = check_samplers(*sm, where); !s) return s;
    if (Status s = split_channels(a, where, &*ch, out); !s) return s;
    out->sampler_counts.push_back(sm->size());
  }
  return Status();
}

Status check_buffers(const json& doc, bool binary, bool has_bin, std::size_t bin_size) {
  const auto buffers = doc.find("buffers");
  std::size_t buffer_count = 0;
  if (buffers != doc.end()) {
    if (!buffers->is_array()) return fail(ErrorCode::kWrongType, "buffers", "expected an array");
    buffer_count = buffers->size();
    for (std::size_t i = 0; i < buffers->size(); ++i)
      if (Status s = check_buffer((*buffers)[i], i, binary, has_bin, bin_size); !s) return s;
  }
  return check_buffer_references(doc, buffer_count);
}

Status check_required_extensions(const json& doc, ImportReport* report) {
  const auto it = doc.find("extensionsRequired");
  if (it == doc.end()) return Status();
  if (!it->is_array()) return fail(ErrorCode::kWrongType, "extensionsRequired", "expected an array");
  for (const json& e : *it) {
    if (!e.is_string()) return fail(ErrorCode::kWrongType, "extensionsRequired", "expected strings");
    const std::string name = e.get<std::string>();
    if (name == "KHR_animation_pointer") continue;
    if (harmless_extension(name)) {
      report->warn("extensionsRequired", name + " does not touch animation data; accepted without support");
      continue;
    }
    return fail(ErrorCode::kUnsupported, "extensionsRequired", name + " is not supported (it may change animation data)");
  }
  return Status();
}

}  // namespace pathrail::gltf_loader
