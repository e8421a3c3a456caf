// Hardened glTF 2.0 loader: our own file read, JSON pre-pass (depth, KHR_animation_pointer
// channels taken out, index sanity), tinygltf 2.7.0 sandboxed, then full validation of everything
// animation sampling touches. See gltf.hpp.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "pathrail/gltf.hpp"

namespace pathrail {

namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Small helpers

Status fail(ErrorCode code, std::string location, std::string message) {
  return Status(code, std::move(location), std::move(message));
}

std::string idx(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

bool checked_add(std::uint64_t a, std::uint64_t b, std::uint64_t* out) { return !__builtin_add_overflow(a, b, out); }
bool checked_mul(std::uint64_t a, std::uint64_t b, std::uint64_t* out) { return !__builtin_mul_overflow(a, b, out); }

std::string first_line(const std::string& s) {
  std::string out = s.substr(0, s.find('\n'));
  while (!out.empty() && (out.back() == '\r' || out.back() == ' ')) out.pop_back();
  return out;
}

// Reads a whole file through an fd: must be a regular file no larger than `cap`. O_NONBLOCK so a
// FIFO never blocks the open; O_NOFOLLOW is not used (the sandbox resolves symlinks itself).
Status read_regular_file(const std::string& filename, std::size_t cap, std::string* out) {
  const int fd = ::open(filename.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(ErrorCode::kIoError, "", filename + ": cannot open: " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail(ErrorCode::kIoError, "", filename + ": not a regular file");
  }
  if (static_cast<std::uint64_t>(st.st_size) > cap) {
    ::close(fd);
    return fail(ErrorCode::kLimitExceeded, "",
                filename + ": " + std::to_string(st.st_size) + " bytes, more than the limit of " + std::to_string(cap));
  }
  out->assign(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < out->size()) {
    const ssize_t n = ::read(fd, &(*out)[done], out->size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return fail(ErrorCode::kIoError, "", filename + ": read failed");
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return Status();
}

// ---------------------------------------------------------------------------------------------
// File-system sandbox for tinygltf (2.7.0 has no URI callbacks; these are its only way to files).

struct Sandbox {
  std::filesystem::path root;  // canonical asset folder; empty = refuse every file
  std::size_t max_bytes = 0;
  // The first file refused for its size (tinygltf would report it as a plain load failure).
  Status limit_error;
  std::string limit_file;  // as tinygltf asked for it
};

// The canonical form of `filename` when it is a regular file inside the sandbox, else empty.
std::string sandboxed(const std::string& filename, const Sandbox& box) {
  if (box.root.empty() || filename.empty()) return {};
  std::error_code ec;
  const std::filesystem::path p(filename);
  for (const auto& part : p)
    if (part == "..") return {};  // no climbing, even when it would land inside again
  const std::filesystem::path canon = std::filesystem::canonical(p, ec);  // resolves symlinks
  if (ec) return {};
  auto r = box.root.begin();
  auto c = canon.begin();
  for (; r != box.root.end(); ++r, ++c)
    if (c == canon.end() || *r != *c) return {};
  if (!std::filesystem::is_regular_file(canon, ec) || ec) return {};
  return canon.string();
}

bool fs_file_exists(const std::string& abs_filename, void* user) {
  try {
    return !sandboxed(abs_filename, *static_cast<Sandbox*>(user)).empty();
  } catch (...) {
    return false;
  }
}

std::string fs_expand(const std::string& path, void*) { return path; }  // never expand anything

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& filename, void* user) {
  try {
    const Sandbox& box = *static_cast<Sandbox*>(user);
    const std::string canon = sandboxed(filename, box);
    if (canon.empty()) {
      if (err) *err += "refused to read '" + filename + "' (outside the asset folder, or not a regular file)\n";
      return false;
    }
    std::string bytes;
    const Status s = read_regular_file(canon, box.max_bytes, &bytes);
    if (s.code() == ErrorCode::kLimitExceeded && box.limit_error.ok()) {
      Sandbox& writable = *static_cast<Sandbox*>(user);
      writable.limit_error = s;
      writable.limit_file = filename;
    }
    if (!s) {
      if (err) *err += s.message() + "\n";
      return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (...) {
    if (err) *err += "cannot read '" + filename + "'\n";
    return false;
  }
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is disabled while importing\n";
  return false;
}

// Images are never decoded: the image keeps its uri/bufferView and no pixels.
bool noop_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                       void*) {
  return true;
}

// ---------------------------------------------------------------------------------------------
// JSON pre-pass

// One SAX pass before any DOM is built (nlohmann's SAX parser is iterative, so a hostile depth
// never reaches a recursive parser): nesting deeper than max_depth is kLimitExceeded, and a key
// repeated in one object is kDuplicateName (nlohmann would keep the last one silently). Locations
// are glTF-style ("nodes[0].name"). Syntax errors are left to the DOM parse that follows.
class GltfPrePass {
 public:
  explicit GltfPrePass(int max_depth) : max_depth_(max_depth) {}
  const Status& status() const { return status_; }

  bool null() { return scalar(); }
  bool boolean(bool) { return scalar(); }
  bool number_integer(json::number_integer_t) { return scalar(); }
  bool number_unsigned(json::number_unsigned_t) { return scalar(); }
  bool number_float(json::number_float_t, const json::string_t&) { return scalar(); }
  bool string(json::string_t&) { return scalar(); }
  bool binary(json::binary_t&) { return scalar(); }
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& key) {
    Frame& top = stack_.back();
    top.key = key;
    if (!top.keys.insert(key).second)
      return fail(ErrorCode::kDuplicateName, value_location(), "duplicate key \"" + key + "\" (JSON keeps only one)");
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

 private:
  struct Frame {
    std::string location;
    bool array = false;
    std::size_t next_index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::string value_location() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    if (top.array) return top.location + "[" + std::to_string(top.next_index) + "]";
    return top.location.empty() ? top.key : top.location + "." + top.key;
  }
  bool scalar() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().next_index;
    return true;
  }
  bool open(bool array) {
    std::string location = value_location();
    if (stack_.size() + 1 > static_cast<std::size_t>(std::max(max_depth_, 0)))
      return fail(ErrorCode::kLimitExceeded, std::move(location),
                  "JSON nested deeper than " + std::to_string(max_depth_) + " levels of arrays and objects");
    scalar();
    Frame frame;
    frame.location = std::move(location);
    frame.array = array;
    stack_.push_back(std::move(frame));
    return true;
  }
  bool close() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }
  bool fail(ErrorCode code, std::string location, std::string message) {
    if (status_.ok()) status_ = Status(code, std::move(location), std::move(message));
    return false;
  }

  int max_depth_;
  std::vector<Frame> stack_;
  Status status_;
};

Status check_structure(std::string_view text, int max_depth) {
  GltfPrePass pre(max_depth);
  json::sax_parse(text.begin(), text.end(), &pre, nlohmann::detail::input_format_t::json, /*strict=*/true);
  return pre.status();
}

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

Status prepass(json* doc, Prepass* out) {
  if (!doc->is_object()) return fail(ErrorCode::kWrongType, "", "the glTF JSON is not an object");
  const auto check_array_indices = [&](const char* array, std::initializer_list<const char*> keys) -> Status {
    const auto it = doc->find(array);
    if (it == doc->end()) return Status();
    if (!it->is_array()) return fail(ErrorCode::kWrongType, array, "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i)
      for (const char* k : keys)
        if (Status s = check_index_field((*it)[i], k, idx(array, i)); !s) return s;
    return Status();
  };
  if (Status s = check_array_indices("accessors", {"bufferView"}); !s) return s;
  if (Status s = check_array_indices("bufferViews", {"buffer"}); !s) return s;
  if (Status s = check_array_indices("nodes", {"camera", "mesh", "skin"}); !s) return s;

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
    for (std::size_t s = 0; s < sm->size(); ++s) {
      const std::string sw = where + "." + idx("samplers", s);
      const json& sampler = (*sm)[s];
      if (!sampler.is_object()) return fail(ErrorCode::kWrongType, sw, "expected an object");
      for (const char* k : {"input", "output"}) {
        if (!sampler.contains(k)) return fail(ErrorCode::kMissingField, sw + "." + k, "missing");
        if (Status st = check_index_field(sampler, k, sw); !st) return st;
      }
      if (sampler.contains("interpolation") && !sampler["interpolation"].is_string())
        return fail(ErrorCode::kWrongType, sw + ".interpolation", "expected a string");
    }
    std::vector<std::size_t> kept;
    json remaining = json::array();
    for (std::size_t c = 0; c < ch->size(); ++c) {
      const std::string cw = where + "." + idx("channels", c);
      json& channel = (*ch)[c];
      if (!channel.is_object()) return fail(ErrorCode::kWrongType, cw, "expected an object");
      if (!channel.contains("sampler")) return fail(ErrorCode::kMissingField, cw + ".sampler", "missing");
      if (Status st = check_index_field(channel, "sampler", cw); !st) return st;
      const auto target = channel.find("target");
      if (target == channel.end() || !target->is_object())
        return fail(ErrorCode::kMissingField, cw + ".target", "missing");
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
    out->channel_counts.push_back(ch->size());
    out->sampler_counts.push_back(sm->size());
    // tinygltf sees only the node channels; the pointer channels are merged back in file order.
    *ch = std::move(remaining);
    out->kept_channels.push_back(std::move(kept));
  }
  return Status();
}

// Buffers and the references into them, checked before tinygltf so each error names its object
// (tinygltf reports them, if at all, as one unlocated line): byteLength an integer >= 1; the GLB
// BIN chunk holding buffer 0 (byteLength up to 3 bytes below the padded chunk, spec 4.4.3.3); data:
// URIs of an allowed media type, base64, decoding to exactly byteLength bytes (checked from the
// text's length, so a huge declared size never allocates); accessor.bufferView and
// bufferView.buffer in range.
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

Status check_buffers(const json& doc, bool binary, bool has_bin, std::size_t bin_size) {
  const auto buffers = doc.find("buffers");
  std::size_t buffer_count = 0;
  if (buffers != doc.end()) {
    if (!buffers->is_array()) return fail(ErrorCode::kWrongType, "buffers", "expected an array");
    buffer_count = buffers->size();
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      const json& b = (*buffers)[i];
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
        continue;
      }
      if (!uri_it->is_string()) return fail(ErrorCode::kWrongType, w + ".uri", "expected a string");
      if (length == 0) return fail(ErrorCode::kOutOfRange, w + ".byteLength", "must be at least 1");
      const std::string& uri = uri_it->get_ref<const std::string&>();
      if (uri.rfind("data:", 0) != 0) continue;  // an external file: the sandbox decides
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
    }
  }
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
    }
  }
  return Status();
}

// ---------------------------------------------------------------------------------------------
// GLB container

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::uint32_t read_u32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(u[0]) | (static_cast<std::uint32_t>(u[1]) << 8) |
         (static_cast<std::uint32_t>(u[2]) << 16) | (static_cast<std::uint32_t>(u[3]) << 24);
}
void put_u32(std::string* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

Status split_glb(std::string_view bytes, std::string_view* json_text, std::string_view* bin, bool* has_bin) {
  if (bytes.size() < 20) return fail(ErrorCode::kParseError, "glb", "shorter than a GLB header and one chunk");
  const std::uint32_t version = read_u32(bytes.data() + 4);
  const std::uint32_t length = read_u32(bytes.data() + 8);
  if (version != 2) return fail(ErrorCode::kUnsupported, "glb", "version " + std::to_string(version) + ", expected 2");
  if (length != bytes.size())
    return fail(ErrorCode::kParseError, "glb", "header length " + std::to_string(length) + " but the file has " +
                                                   std::to_string(bytes.size()) + " bytes");
  const std::uint64_t json_len = read_u32(bytes.data() + 12);
  if (read_u32(bytes.data() + 16) != kChunkJson) return fail(ErrorCode::kParseError, "glb", "the first chunk is not JSON");
  if (json_len == 0 || 20 + json_len > bytes.size())
    return fail(ErrorCode::kParseError, "glb", "the JSON chunk's length runs past the end of the file");
  // Spec 4.4.3: every chunk starts and ends on a 4-byte boundary (padded with spaces or zeros).
  if (json_len % 4 != 0)
    return fail(ErrorCode::kParseError, "glb", "the JSON chunk's length " + std::to_string(json_len) +
                                                   " is not a multiple of 4");
  *json_text = bytes.substr(20, static_cast<std::size_t>(json_len));
  *has_bin = false;
  std::uint64_t pos = 20 + json_len;
  if (pos + 8 <= bytes.size()) {
    const std::uint64_t bin_len = read_u32(bytes.data() + pos);
    const std::uint32_t type = read_u32(bytes.data() + pos + 4);
    if (type == kChunkBin) {
      if (pos + 8 + bin_len > bytes.size())
        return fail(ErrorCode::kParseError, "glb", "the BIN chunk's length runs past the end of the file");
      if (bin_len % 4 != 0)
        return fail(ErrorCode::kParseError, "glb", "the BIN chunk's length " + std::to_string(bin_len) +
                                                       " is not a multiple of 4");
      *bin = bytes.substr(static_cast<std::size_t>(pos + 8), static_cast<std::size_t>(bin_len));
      *has_bin = true;
    }
  }
  return Status();
}

std::string make_glb(const std::string& json_text, std::string_view bin, bool has_bin) {
  std::string j = json_text;
  while (j.size() % 4) j.push_back(' ');
  std::string b(bin);
  while (b.size() % 4) b.push_back('\0');
  std::string out;
  const std::size_t total = 12 + 8 + j.size() + (has_bin ? 8 + b.size() : 0);
  put_u32(&out, kGlbMagic);
  put_u32(&out, 2);
  put_u32(&out, static_cast<std::uint32_t>(total));
  put_u32(&out, static_cast<std::uint32_t>(j.size()));
  put_u32(&out, kChunkJson);
  out += j;
  if (has_bin) {
    put_u32(&out, static_cast<std::uint32_t>(b.size()));
    put_u32(&out, kChunkBin);
    out += b;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Accessors

struct AccessorRule {
  int type;                      // TINYGLTF_TYPE_*
  bool allow_normalized_ints;    // byte/ubyte/short/ushort with normalized = true
  bool allow_plain_ints;         // non-normalized ints converted to float (pointer float data)
};

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}
const char* component_name(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    default: return "an unknown component type";
  }
}

// Decodes one component per the spec (3.11): normalized integers by max(c / (2^(n-1) - 1), -1) or
// c / (2^n - 1); floats as they are.
double decode(const unsigned char* p, int ct, bool normalized) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return static_cast<double>(f);
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = static_cast<double>(static_cast<std::int8_t>(p[0]));
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double c = static_cast<double>(p[0]);
      return normalized ? c / 255.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      const double c = static_cast<double>(v);
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      const double c = static_cast<double>(v);
      return normalized ? c / 65535.0 : c;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<double>(v);
    }
  }
}

// Reads accessor `index` (referenced from `where`) into `out` as doubles, after checking every
// index, extent (overflow-checked), alignment and format rule. *count gets the element count.
Status read_accessor(const tinygltf::Model& m, int index, const std::string& where, const AccessorRule& rule,
                     std::size_t max_elements, std::vector<double>* out, std::size_t* count,
                     const tinygltf::Accessor** accessor_out = nullptr) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    return fail(ErrorCode::kOutOfRange, where, "accessor " + std::to_string(index) + " does not exist (" +
                                                   std::to_string(m.accessors.size()) + " accessors)");
  const tinygltf::Accessor& acc = m.accessors[static_cast<std::size_t>(index)];
  if (accessor_out) *accessor_out = &acc;
  const std::string aname = idx("accessors", static_cast<std::size_t>(index));
  const int ct = acc.componentType;
  const int csize = component_size(ct);
  const int ncomp = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
  const bool is_float = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool small_int = ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                         ct == TINYGLTF_COMPONENT_TYPE_SHORT || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  bool format_ok = acc.type == rule.type && csize > 0 && ncomp > 0;
  if (format_ok) {
    if (is_float) format_ok = !acc.normalized;
    else if (small_int && acc.normalized) format_ok = rule.allow_normalized_ints;
    else format_ok = rule.allow_plain_ints && !acc.normalized;
  }
  if (!format_ok) {
    std::string expected = std::string(type_name(rule.type)) + " float";
    if (rule.allow_normalized_ints) expected += " or normalized byte/unsigned byte/short/unsigned short";
    return fail(ErrorCode::kWrongType, where,
                aname + " is " + type_name(acc.type) + " " + (acc.normalized ? "normalized " : "") + component_name(ct) +
                    ", expected " + expected);
  }
  if (acc.sparse.isSparse) return fail(ErrorCode::kUnsupported, where, aname + " is sparse (not supported for animation data)");
  if (acc.count == 0) return fail(ErrorCode::kBadCount, where, aname + " has count 0");
  if (acc.count > max_elements)
    return fail(ErrorCode::kLimitExceeded, where, aname + " has " + std::to_string(acc.count) + " elements, more than " +
                                                      std::to_string(max_elements));
  const std::uint64_t n = acc.count, nc = static_cast<std::uint64_t>(ncomp), cs = static_cast<std::uint64_t>(csize);
  const std::uint64_t elem = nc * cs;
  *count = acc.count;
  if (acc.bufferView < 0) {  // no bufferView: all zeros (3.6.2.3)
    out->assign(static_cast<std::size_t>(n * nc), 0.0);
    return Status();
  }
  if (static_cast<std::size_t>(acc.bufferView) >= m.bufferViews.size())
    return fail(ErrorCode::kOutOfRange, aname + ".bufferView", "bufferView " + std::to_string(acc.bufferView) + " does not exist");
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  const std::string vname = idx("bufferViews", static_cast<std::size_t>(acc.bufferView));
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    return fail(ErrorCode::kOutOfRange, vname + ".buffer", "buffer " + std::to_string(view.buffer) + " does not exist");
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  std::uint64_t view_end = 0;
  if (!checked_add(view.byteOffset, view.byteLength, &view_end) || view_end > data.size())
    return fail(ErrorCode::kOutOfRange, vname, "byteOffset + byteLength runs past the end of its buffer (" +
                                                   std::to_string(data.size()) + " bytes)");
  const std::uint64_t stride = view.byteStride ? view.byteStride : elem;
  if (view.byteStride && (view.byteStride < elem || view.byteStride % cs != 0 || view.byteStride > 252))
    return fail(ErrorCode::kOutOfRange, vname + ".byteStride",
                "byteStride " + std::to_string(view.byteStride) + " is invalid for " + aname);
  std::uint64_t start = 0;
  if (acc.byteOffset % cs != 0 || !checked_add(view.byteOffset, acc.byteOffset, &start) || start % cs != 0)
    return fail(ErrorCode::kOutOfRange, aname + ".byteOffset", "not a multiple of the component size");
  std::uint64_t span = 0, end = 0;
  if (!checked_mul(stride, n - 1, &span) || !checked_add(span, elem, &span) || !checked_add(acc.byteOffset, span, &end) ||
      end > view.byteLength)
    return fail(ErrorCode::kOutOfRange, aname, "count " + std::to_string(acc.count) + " does not fit in " + vname + " (" +
                                                   std::to_string(view.byteLength) + " bytes)");
  out->resize(static_cast<std::size_t>(n * nc));
  const unsigned char* base = data.data() + start;
  for (std::uint64_t e = 0; e < n; ++e)
    for (std::uint64_t c = 0; c < nc; ++c)
      (*out)[static_cast<std::size_t>(e * nc + c)] = decode(base + e * stride + c * cs, ct, acc.normalized);
  return Status();
}

// ---------------------------------------------------------------------------------------------
// Validation and conversion

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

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

bool harmless_extension(const std::string& name) {
  static const char* const kHarmless[] = {
      "KHR_mesh_quantization", "KHR_texture_transform", "KHR_texture_basisu", "KHR_draco_mesh_compression",
      "KHR_lights_punctual", "KHR_materials_variants", "KHR_xmp_json_ld", "EXT_texture_webp", "EXT_texture_avif",
      "KHR_materials_"};
  for (const char* h : kHarmless)
    if (name == h || (std::string(h).back() == '_' && name.rfind(h, 0) == 0)) return true;
  return false;
}

Status convert_nodes(const tinygltf::Model& m, GltfDocument* doc) {
  for (std::size_t i = 0; i < m.cameras.size(); ++i) {
    const tinygltf::Camera& c = m.cameras[i];
    const std::string w = idx("cameras", i);
    GltfCamera cam;
    cam.name = c.name;
    if (c.type == "perspective") {
      const auto& p = c.perspective;
      cam.yfov = p.yfov;
      cam.aspect_ratio = p.aspectRatio;
      cam.znear = p.znear;
      cam.zfar = p.zfar;
      if (!(std::isfinite(p.yfov) && p.yfov > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".perspective.yfov", "must be > 0");
      if (!(std::isfinite(p.znear) && p.znear > 0.0)) return fail(ErrorCode::kOutOfRange, w + ".perspective.znear", "must be > 0");
      if (!(std::isfinite(p.aspectRatio) && p.aspectRatio >= 0.0))
        return fail(ErrorCode::kOutOfRange, w + ".perspective.aspectRatio", "must be > 0");
      if (!(std::isfinite(p.zfar) && (p.zfar == 0.0 || p.zfar > p.znear)))
        return fail(ErrorCode::kOutOfRange, w + ".perspective.zfar", "must be greater than znear");
    } else if (c.type == "orthographic") {
      const auto& o = c.orthographic;
      cam.perspective = false;
      cam.xmag = o.xmag;
      cam.ymag = o.ymag;
      cam.znear = o.znear;
      cam.zfar = o.zfar;
      if (!(std::isfinite(o.xmag) && o.xmag != 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.xmag", "must be non-zero");
      if (!(std::isfinite(o.ymag) && o.ymag != 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.ymag", "must be non-zero");
      if (!(std::isfinite(o.znear) && o.znear >= 0.0)) return fail(ErrorCode::kOutOfRange, w + ".orthographic.znear", "must be >= 0");
      if (!(std::isfinite(o.zfar) && o.zfar > 0.0 && o.zfar > o.znear))
        return fail(ErrorCode::kOutOfRange, w + ".orthographic.zfar", "must be > 0 and greater than znear");
    } else {
      return fail(ErrorCode::kUnknownValue, w + ".type", "'" + c.type + "' is not perspective or orthographic");
    }
    doc->cameras.push_back(cam);
  }
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    const std::string w = idx("nodes", i);
    GltfNode node;
    node.name = n.name;
    double t[3] = {0, 0, 0}, r[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1}, mat[16];
    if (Status st = read_vec(n.translation, 3, w + ".translation", t); !st) return st;
    if (Status st = read_vec(n.rotation, 4, w + ".rotation", r); !st) return st;
    if (Status st = read_vec(n.scale, 3, w + ".scale", s); !st) return st;
    if (Status st = read_vec(n.matrix, 16, w + ".matrix", mat); !st) return st;
    node.has_matrix = !n.matrix.empty();
    node.rest.position = glm::dvec3(t[0], t[1], t[2]);
    node.rest.rotation = glm::dquat(r[3], r[0], r[1], r[2]);  // glTF x, y, z, w -> glm (w, x, y, z)
    node.rest.scale = glm::dvec3(s[0], s[1], s[2]);
    if (n.camera >= 0 && static_cast<std::size_t>(n.camera) >= m.cameras.size())
      return fail(ErrorCode::kOutOfRange, w + ".camera", "camera " + std::to_string(n.camera) + " does not exist");
    node.camera = n.camera;
    if (n.mesh >= 0) {
      if (static_cast<std::size_t>(n.mesh) >= m.meshes.size())
        return fail(ErrorCode::kOutOfRange, w + ".mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
      const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(n.mesh)];
      node.mesh = n.mesh;
      node.morph_targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
      node.weights.assign(node.morph_targets, 0.0);
      const std::vector<double>& w8 = !n.weights.empty() ? n.weights : mesh.weights;
      if (!w8.empty()) {
        if (w8.size() != node.morph_targets)
          return fail(ErrorCode::kBadCount, w + ".weights",
                      std::to_string(w8.size()) + " weights for " + std::to_string(node.morph_targets) + " morph targets");
        if (!all_finite(w8)) return fail(ErrorCode::kNotFinite, w + ".weights", "not finite");
        node.weights = w8;
      }
    }
    for (int c : n.children) {
      if (c < 0 || static_cast<std::size_t>(c) >= m.nodes.size())
        return fail(ErrorCode::kOutOfRange, w + ".children", "node " + std::to_string(c) + " does not exist");
      node.children.push_back(c);
    }
    doc->nodes.push_back(std::move(node));
  }
  return Status();
}

struct ChannelSource {
  std::size_t file_index = 0;
  int sampler = -1;
  int node = -1;
  std::string path;     // translation | rotation | scale | weights | pointer
  std::string pointer;  // KHR_animation_pointer
};

// Parses "/cameras/N/perspective/yfov"-style and "/nodes/N/rotation"-style pointers. Returns
// false (with a reason) for pointers this library does not animate.
bool parse_pointer(const std::string& pointer, const GltfDocument& doc, GltfChannel* ch, std::string* why, bool* is_error) {
  *is_error = false;
  std::vector<std::string> parts;
  if (pointer.empty() || pointer[0] != '/') {
    *why = "not a JSON pointer";
    *is_error = true;
    return false;
  }
  std::size_t pos = 1;
  while (true) {
    const std::size_t next = pointer.find('/', pos);
    parts.push_back(pointer.substr(pos, next == std::string::npos ? std::string::npos : next - pos));
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  const auto parse_index = [](const std::string& s, std::size_t* out) {
    if (s.empty() || s.size() > 9 || (s.size() > 1 && s[0] == '0')) return false;
    std::size_t v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      v = v * 10 + static_cast<std::size_t>(c - '0');
    }
    *out = v;
    return true;
  };
  std::size_t i = 0;
  if (parts.size() >= 3 && parts[0] == "nodes" && parse_index(parts[1], &i)) {
    if (i >= doc.nodes.size()) {
      *why = "node " + std::to_string(i) + " does not exist";
      *is_error = true;
      return false;
    }
    if (parts.size() == 3) {
      static const std::pair<const char*, GltfTargetPath> kPaths[] = {{"translation", GltfTargetPath::kTranslation},
                                                                      {"rotation", GltfTargetPath::kRotation},
                                                                      {"scale", GltfTargetPath::kScale},
                                                                      {"weights", GltfTargetPath::kWeights}};
      for (const auto& p : kPaths)
        if (parts[2] == p.first) {
          ch->node = static_cast<int>(i);
          ch->path = p.second;
          return true;
        }
    }
    *why = "this node property is not animated by pathrail";
    return false;
  }
  if (parts.size() == 4 && parts[0] == "cameras" && parse_index(parts[1], &i)) {
    if (i >= doc.cameras.size()) {
      *why = "camera " + std::to_string(i) + " does not exist";
      *is_error = true;
      return false;
    }
    const GltfCamera& cam = doc.cameras[i];
    struct Prop {
      const char* kind;
      const char* name;
      GltfCameraProperty property;
    };
    static const Prop kProps[] = {{"perspective", "yfov", GltfCameraProperty::kYfov},
                                  {"perspective", "aspectRatio", GltfCameraProperty::kAspectRatio},
                                  {"perspective", "znear", GltfCameraProperty::kPerspectiveZnear},
                                  {"perspective", "zfar", GltfCameraProperty::kPerspectiveZfar},
                                  {"orthographic", "xmag", GltfCameraProperty::kXmag},
                                  {"orthographic", "ymag", GltfCameraProperty::kYmag},
                                  {"orthographic", "znear", GltfCameraProperty::kOrthoZnear},
                                  {"orthographic", "zfar", GltfCameraProperty::kOrthoZfar}};
    for (const Prop& p : kProps) {
      if (parts[2] != p.kind || parts[3] != p.name) continue;
      if ((parts[2] == "perspective") != cam.perspective) {
        *why = "camera " + std::to_string(i) + " is not " + parts[2];
        *is_error = true;
        return false;
      }
      if ((p.property == GltfCameraProperty::kAspectRatio && cam.aspect_ratio == 0.0) ||
          (p.property == GltfCameraProperty::kPerspectiveZfar && cam.zfar == 0.0)) {
        *why = "camera " + std::to_string(i) + " has no " + parts[3] + " to animate";
        *is_error = true;
        return false;
      }
      ch->camera = static_cast<int>(i);
      ch->path = GltfTargetPath::kCameraProperty;
      ch->property = p.property;
      return true;
    }
  }
  *why = "this property is not animated by pathrail";
  return false;
}

Status convert_animations(const tinygltf::Model& m, const Prepass& pre, const GltfReadOptions& options, GltfDocument* doc) {
  if (m.animations.size() != pre.kept_channels.size())
    return fail(ErrorCode::kParseError, "animations", "tinygltf read a different number of animations");
  for (std::size_t a = 0; a < m.animations.size(); ++a) {
    const tinygltf::Animation& anim = m.animations[a];
    const std::string aw = idx("animations", a);
    if (anim.samplers.size() != pre.sampler_counts[a] || anim.channels.size() != pre.kept_channels[a].size())
      return fail(ErrorCode::kParseError, aw, "tinygltf dropped channels or samplers");
    GltfAnimation out;
    out.name = anim.name;
    out.samplers.resize(anim.samplers.size());

    // Every channel in file order: the ones tinygltf read, and the pointer channels read here.
    std::vector<ChannelSource> sources;
    for (std::size_t k = 0; k < anim.channels.size(); ++k) {
      const tinygltf::AnimationChannel& c = anim.channels[k];
      sources.push_back({pre.kept_channels[a][k], c.sampler, c.target_node, c.target_path, {}});
    }
    for (const PointerChannel& pc : pre.pointer_channels) {
      if (pc.animation != a) continue;
      ChannelSource s;
      s.file_index = pc.file_index;
      s.sampler = pc.channel["sampler"].get<int>();
      s.path = pc.channel["target"]["path"].get<std::string>();
      const std::string cw = aw + "." + idx("channels", pc.file_index) + ".target";
      if (s.path != "pointer") {
        doc->warnings.push_back(cw + ": channel without a node ignored");
        continue;
      }
      const json& t = pc.channel["target"];
      const json* p = nullptr;
      if (t.contains("extensions") && t["extensions"].is_object() && t["extensions"].contains("KHR_animation_pointer") &&
          t["extensions"]["KHR_animation_pointer"].is_object() &&
          t["extensions"]["KHR_animation_pointer"].contains("pointer"))
        p = &t["extensions"]["KHR_animation_pointer"]["pointer"];
      if (!p || !p->is_string())
        return fail(ErrorCode::kMissingField, cw + ".extensions.KHR_animation_pointer.pointer", "missing or not a string");
      s.pointer = p->get<std::string>();
      sources.push_back(std::move(s));
    }
    std::sort(sources.begin(), sources.end(),
              [](const ChannelSource& x, const ChannelSource& y) { return x.file_index < y.file_index; });

    // The layout each sampler is read with (fixed by the first channel that uses it).
    struct Layout {
      bool used = false;
      GltfTargetPath path = GltfTargetPath::kTranslation;
      std::size_t targets = 1;
      std::size_t first_channel = 0;
    };
    std::vector<Layout> layouts(anim.samplers.size());
    std::map<std::pair<int, int>, std::size_t> node_targets;  // (node, path) -> channel
    std::map<std::pair<int, int>, std::size_t> camera_targets;
    for (const ChannelSource& s : sources) {
      const std::string cw = aw + "." + idx("channels", s.file_index);
      if (s.sampler < 0 || static_cast<std::size_t>(s.sampler) >= anim.samplers.size())
        return fail(ErrorCode::kOutOfRange, cw + ".sampler",
                    "sampler " + std::to_string(s.sampler) + " does not exist (" + std::to_string(anim.samplers.size()) +
                        " samplers)");
      GltfChannel ch;
      ch.sampler = static_cast<std::size_t>(s.sampler);
      ch.file_index = s.file_index;
      ch.pointer = s.pointer;
      if (!s.pointer.empty()) {
        std::string why;
        bool is_error = false;
        if (!parse_pointer(s.pointer, *doc, &ch, &why, &is_error)) {
          const std::string where = cw + ".target.extensions.KHR_animation_pointer.pointer";
          if (is_error) return fail(ErrorCode::kOutOfRange, where, "'" + s.pointer + "': " + why);
          doc->warnings.push_back(where + ": '" + s.pointer + "': " + why + "; channel ignored");
          continue;
        }
      } else {
        if (s.node < 0 || static_cast<std::size_t>(s.node) >= doc->nodes.size())
          return fail(ErrorCode::kOutOfRange, cw + ".target.node", "node " + std::to_string(s.node) + " does not exist");
        ch.node = s.node;
        if (s.path == "translation") ch.path = GltfTargetPath::kTranslation;
        else if (s.path == "rotation") ch.path = GltfTargetPath::kRotation;
        else if (s.path == "scale") ch.path = GltfTargetPath::kScale;
        else if (s.path == "weights") ch.path = GltfTargetPath::kWeights;
        else return fail(ErrorCode::kUnknownValue, cw + ".target.path", "'" + s.path + "' is not translation, rotation, scale or weights");
      }
      std::size_t targets = 1;
      if (ch.node >= 0) {
        const GltfNode& node = doc->nodes[static_cast<std::size_t>(ch.node)];
        const std::string tw = s.pointer.empty() ? cw + ".target.node" : cw + ".target.extensions.KHR_animation_pointer.pointer";
        if (node.has_matrix)
          return fail(ErrorCode::kUnsupported, tw, "node " + std::to_string(ch.node) + " has a matrix; animated nodes must use TRS");
        if (ch.path == GltfTargetPath::kWeights) {
          if (node.morph_targets == 0)
            return fail(ErrorCode::kUnsupported, tw, "node " + std::to_string(ch.node) + " has no morph targets to weight");
          targets = node.morph_targets;
        }
        const auto key = std::make_pair(ch.node, static_cast<int>(ch.path));
        if (const auto it = node_targets.find(key); it != node_targets.end())
          return fail(ErrorCode::kDuplicateName, cw + ".target",
                      "node " + std::to_string(ch.node) + " " + gltf_target_path_name(ch.path) + " is already animated by channels[" +
                          std::to_string(it->second) + "]");
        node_targets[key] = s.file_index;
      } else {
        const auto key = std::make_pair(ch.camera, static_cast<int>(ch.property));
        if (const auto it = camera_targets.find(key); it != camera_targets.end())
          return fail(ErrorCode::kDuplicateName, cw + ".target", "'" + s.pointer + "' is already animated by channels[" +
                                                                      std::to_string(it->second) + "]");
        camera_targets[key] = s.file_index;
      }
      Layout& layout = layouts[ch.sampler];
      if (!layout.used) {
        layout = {true, ch.path, targets, s.file_index};
      } else if (layout.path != ch.path || layout.targets != targets) {
        return fail(ErrorCode::kUnsupported, cw + ".sampler",
                    "sampler " + std::to_string(ch.sampler) + " is shared with channels[" + std::to_string(layout.first_channel) +
                        "] for a different kind of target");
      }
      out.channels.push_back(std::move(ch));
    }

    for (std::size_t si = 0; si < anim.samplers.size(); ++si) {
      const tinygltf::AnimationSampler& src = anim.samplers[si];
      const std::string sw = aw + "." + idx("samplers", si);
      GltfSampler& dst = out.samplers[si];
      if (src.interpolation == "LINEAR") dst.interpolation = GltfInterpolation::kLinear;
      else if (src.interpolation == "STEP") dst.interpolation = GltfInterpolation::kStep;
      else if (src.interpolation == "CUBICSPLINE") dst.interpolation = GltfInterpolation::kCubicSpline;
      else return fail(ErrorCode::kUnknownValue, sw + ".interpolation", "'" + src.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");
      dst.input_accessor = src.input;
      dst.output_accessor = src.output;
      const bool cubic = dst.interpolation == GltfInterpolation::kCubicSpline;
      // Input: SCALAR float with min/max, finite, >= 0, strictly increasing.
      std::size_t keys = 0;
      const tinygltf::Accessor* in_acc = nullptr;
      if (Status st = read_accessor(m, src.input, sw + ".input", {TINYGLTF_TYPE_SCALAR, false, false}, options.max_keys,
                                    &dst.times, &keys, &in_acc);
          !st)
        return st;
      if (in_acc->minValues.size() != 1 || in_acc->maxValues.size() != 1)
        return fail(ErrorCode::kMissingField, sw + ".input",
                    idx("accessors", static_cast<std::size_t>(src.input)) + " has no min/max (required for animation input)");
      for (std::size_t k = 0; k < keys; ++k) {
        const double t = dst.times[k];
        if (!std::isfinite(t)) return fail(ErrorCode::kNotFinite, sw + ".input", "time at key " + std::to_string(k) + " is not finite");
        if (t < 0.0) return fail(ErrorCode::kOutOfRange, sw + ".input", "negative time at key " + std::to_string(k));
        if (k > 0 && !(t > dst.times[k - 1]))
          return fail(ErrorCode::kNotIncreasing, sw + ".input", "times not increasing at key " + std::to_string(k));
      }
      if (cubic && keys < 2)
        return fail(ErrorCode::kTooFewPoints, sw + ".input", "CUBICSPLINE needs at least 2 keys, got " + std::to_string(keys));
      out.duration = std::max(out.duration, dst.times.back());
      const Layout& layout = layouts[si];
      if (!layout.used) {
        doc->warnings.push_back(sw + ": not used by any channel");
        continue;
      }
      AccessorRule rule{TINYGLTF_TYPE_VEC3, false, false};
      std::size_t components = 3;
      switch (layout.path) {
        case GltfTargetPath::kTranslation:
        case GltfTargetPath::kScale: break;
        case GltfTargetPath::kRotation:
          rule = {TINYGLTF_TYPE_VEC4, true, false};
          components = 4;
          break;
        case GltfTargetPath::kWeights:
          rule = {TINYGLTF_TYPE_SCALAR, true, false};
          components = layout.targets;
          break;
        case GltfTargetPath::kCameraProperty:
          rule = {TINYGLTF_TYPE_SCALAR, true, true};
          components = 1;
          break;
      }
      std::size_t elements = 0;
      std::vector<double> raw;
      std::uint64_t limit = 0;
      checked_mul(static_cast<std::uint64_t>(options.max_keys) * 3, static_cast<std::uint64_t>(components), &limit);
      if (Status st = read_accessor(m, src.output, sw + ".output", rule, static_cast<std::size_t>(limit), &raw, &elements); !st)
        return st;
      // Elements are scalars for weights (targets per key), vectors otherwise (one per key).
      const std::uint64_t per_key = layout.path == GltfTargetPath::kWeights ? layout.targets : 1;
      const std::uint64_t expected = static_cast<std::uint64_t>(keys) * (cubic ? 3 : 1) * per_key;
      if (elements != expected)
        return fail(ErrorCode::kBadCount, sw + ".output",
                    "count " + std::to_string(elements) + ", expected " + std::to_string(expected) + " (" +
                        (cubic ? "3 x " : "") + std::to_string(keys) + " keys" +
                        (per_key > 1 ? " x " + std::to_string(per_key) + " morph targets" : "") + ")");
      for (std::size_t i = 0; i < raw.size(); ++i)
        if (!std::isfinite(raw[i]))
          return fail(ErrorCode::kNotFinite, sw + ".output", "value " + std::to_string(i / components) + " is not finite");
      if (layout.path == GltfTargetPath::kRotation) {
        for (std::size_t k = 0; k < keys; ++k) {
          const double* q = raw.data() + (cubic ? 3 * k + 1 : k) * 4;
          const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
          if (!(std::fabs(len - 1.0) <= 0.00769))
            return fail(ErrorCode::kOutOfRange, sw + ".output",
                        "rotation at key " + std::to_string(k) + " is not a unit quaternion (length " + std::to_string(len) + ")");
        }
      }
      dst.values = std::move(raw);
      dst.components = components;
    }
    doc->animations.push_back(std::move(out));
  }
  return Status();
}

// How a sampler's values change between the glTF and the application frame.
enum class FrameClass { kNone, kPosition, kRotation, kScale, kLength };

FrameClass frame_class(const GltfChannel& ch) {
  switch (ch.path) {
    case GltfTargetPath::kTranslation: return FrameClass::kPosition;
    case GltfTargetPath::kRotation: return FrameClass::kRotation;
    case GltfTargetPath::kScale: return FrameClass::kScale;
    case GltfTargetPath::kWeights: return FrameClass::kNone;
    case GltfTargetPath::kCameraProperty:
      switch (ch.property) {
        case GltfCameraProperty::kYfov:
        case GltfCameraProperty::kAspectRatio: return FrameClass::kNone;
        default: return FrameClass::kLength;
      }
  }
  return FrameClass::kNone;
}

// Converts every value (keys and CUBICSPLINE tangents) of a sampler of class `c` with gltf_to_app.
void sampler_to_app(FrameClass c, GltfUpAxis up, double scale, GltfSampler* s) {
  const std::size_t n = s->components;
  if (c == FrameClass::kNone || n == 0) return;
  for (std::size_t e = 0; e + n <= s->values.size(); e += n) {
    double* v = &s->values[e];
    Transform t;
    switch (c) {
      case FrameClass::kPosition:
        t.position = glm::dvec3(v[0], v[1], v[2]);
        t = gltf_to_app(t, up, scale);
        v[0] = t.position.x, v[1] = t.position.y, v[2] = t.position.z;
        break;
      case FrameClass::kRotation:
        t.rotation = glm::dquat(v[3], v[0], v[1], v[2]);  // stored x, y, z, w
        t = gltf_to_app(t, up, scale);
        v[0] = t.rotation.x, v[1] = t.rotation.y, v[2] = t.rotation.z, v[3] = t.rotation.w;
        break;
      case FrameClass::kScale:
        t.scale = glm::dvec3(v[0], v[1], v[2]);
        t = gltf_to_app(t, up, scale);
        v[0] = t.scale.x, v[1] = t.scale.y, v[2] = t.scale.z;
        break;
      case FrameClass::kLength: v[0] *= scale; break;
      case FrameClass::kNone: break;
    }
  }
}

// The validated document, in glTF's frame, into the application's (options.up_axis, unit_scale).
// A sampler shared by channels that convert differently (say a translation and a scale) is
// duplicated so each channel gets its own converted copy.
void document_to_app(const GltfReadOptions& options, GltfDocument* doc) {
  const GltfUpAxis up = options.up_axis;
  const double scale = options.unit_scale;
  if (up == GltfUpAxis::kYUp && scale == 1.0) return;
  for (GltfNode& node : doc->nodes) node.rest = gltf_to_app(node.rest, up, scale);
  for (GltfCamera& cam : doc->cameras) {
    cam.znear *= scale;
    cam.zfar *= scale;  // 0 (infinite) stays 0
    cam.xmag *= scale;
    cam.ymag *= scale;
  }
  for (GltfAnimation& anim : doc->animations) {
    std::vector<FrameClass> classes(anim.samplers.size(), FrameClass::kNone);
    std::vector<bool> claimed(anim.samplers.size(), false);
    for (GltfChannel& ch : anim.channels) {
      const FrameClass c = frame_class(ch);
      if (!claimed[ch.sampler]) {
        claimed[ch.sampler] = true;
        classes[ch.sampler] = c;
      } else if (classes[ch.sampler] != c) {
        anim.samplers.push_back(anim.samplers[ch.sampler]);
        classes.push_back(c);
        claimed.push_back(true);
        ch.sampler = anim.samplers.size() - 1;
      }
    }
    for (std::size_t i = 0; i < anim.samplers.size(); ++i) sampler_to_app(classes[i], up, scale, &anim.samplers[i]);
  }
}

// An external file over max_external_bytes, located at the buffer or image whose uri names it.
Status external_limit_error(const json& doc, const Sandbox& box) {
  for (const char* array : {"buffers", "images"}) {
    const auto it = doc.find(array);
    if (it == doc.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string& uri = item["uri"].get_ref<const std::string&>();
      const std::string& file = box.limit_file;
      if (!uri.empty() && file.size() >= uri.size() && file.compare(file.size() - uri.size(), uri.size(), uri) == 0)
        return fail(ErrorCode::kLimitExceeded, idx(array, i) + ".uri", box.limit_error.message());
    }
  }
  return box.limit_error;
}

Result<GltfDocument> read_gltf_impl(std::string_view bytes, const std::string& base_dir, const GltfReadOptions& options) {
  if (Status s = check_gltf_axes(options.up_axis, options.unit_scale); !s) return s;
  if (bytes.size() > options.max_file_bytes || bytes.size() >= std::numeric_limits<unsigned int>::max())
    return fail(ErrorCode::kLimitExceeded, "", std::to_string(bytes.size()) + " bytes, more than the limit of " +
                                                   std::to_string(options.max_file_bytes));
  const bool binary = bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic;
  std::string_view json_text = bytes, bin;
  bool has_bin = false;
  if (binary)
    if (Status s = split_glb(bytes, &json_text, &bin, &has_bin); !s) return s;
  if (Status s = check_structure(json_text, options.max_json_depth); !s) return s;
  json j = json::parse(json_text.begin(), json_text.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return fail(ErrorCode::kParseError, "", "the glTF JSON is not well-formed");
  Prepass pre;
  if (Status s = prepass(&j, &pre); !s) return s;
  if (Status s = check_buffers(j, binary, has_bin, bin.size()); !s) return s;

  GltfDocument doc;
  // Required extensions: those that only touch meshes, materials, textures or lights are accepted
  // with a warning; KHR_animation_pointer is supported; anything else may change animation data.
  if (const auto it = j.find("extensionsRequired"); it != j.end()) {
    if (!it->is_array()) return fail(ErrorCode::kWrongType, "extensionsRequired", "expected an array");
    for (const json& e : *it) {
      if (!e.is_string()) return fail(ErrorCode::kWrongType, "extensionsRequired", "expected strings");
      const std::string name = e.get<std::string>();
      if (name == "KHR_animation_pointer") continue;
      if (harmless_extension(name)) {
        doc.warnings.push_back("extensionsRequired: " + name + " does not touch animation data; accepted without support");
        continue;
      }
      return fail(ErrorCode::kUnsupported, "extensionsRequired", name + " is not supported (it may change animation data)");
    }
  }

  const std::string text = j.dump();
  Sandbox box;
  box.max_bytes = options.max_external_bytes;
  if (options.allow_external_files && !base_dir.empty()) {
    std::error_code ec;
    box.root = std::filesystem::canonical(base_dir, ec);
    if (ec) box.root.clear();
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(noop_image_loader, nullptr);
  loader.SetFsCallbacks({fs_file_exists, fs_expand, fs_read, fs_write, &box});
  tinygltf::Model model;
  std::string err, warn;
  const std::string dir = box.root.empty() ? std::string("/nonexistent-pathrail-sandbox") : box.root.string();
  bool ok = false;
  if (binary) {
    const std::string glb = make_glb(text, bin, has_bin);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                     static_cast<unsigned int>(glb.size()), dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, text.data(), static_cast<unsigned int>(text.size()), dir);
  }
  if (!box.limit_error.ok()) return external_limit_error(j, box);
  if (!ok || !err.empty())
    return fail(ErrorCode::kParseError, "", "tinygltf: " + (err.empty() ? std::string("load failed") : first_line(err)));
  for (std::size_t pos = 0; pos < warn.size();) {
    const std::size_t end = warn.find('\n', pos);
    const std::string line = warn.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!line.empty()) doc.warnings.push_back("tinygltf: " + line);
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  if (Status s = convert_nodes(model, &doc); !s) return s;
  if (Status s = convert_animations(model, pre, options, &doc); !s) return s;
  document_to_app(options, &doc);
  return doc;
}

}  // namespace

Transform gltf_to_app(const Transform& gltf, GltfUpAxis up_axis, double unit_scale) noexcept {
  Transform app = gltf;
  if (up_axis == GltfUpAxis::kZUp) {
    // A = +90 degrees about X: (x, y, z) -> (x, -z, y). A q A^-1 keeps w and rotates (x, y, z).
    app.position = glm::dvec3(gltf.position.x, -gltf.position.z, gltf.position.y);
    app.rotation = glm::dquat(gltf.rotation.w, gltf.rotation.x, -gltf.rotation.z, gltf.rotation.y);
    app.scale = glm::dvec3(gltf.scale.x, gltf.scale.z, gltf.scale.y);
  }
  app.position *= unit_scale;
  return app;
}

Transform app_to_gltf(const Transform& app, GltfUpAxis up_axis, double unit_scale) noexcept {
  Transform gltf = app;
  const glm::dvec3 p = app.position / unit_scale;
  gltf.position = p;
  if (up_axis == GltfUpAxis::kZUp) {
    // A^-1 = -90 degrees about X: (x, y, z) -> (x, z, -y).
    gltf.position = glm::dvec3(p.x, p.z, -p.y);
    gltf.rotation = glm::dquat(app.rotation.w, app.rotation.x, app.rotation.z, -app.rotation.y);
    gltf.scale = glm::dvec3(app.scale.x, app.scale.z, app.scale.y);
  }
  return gltf;
}

Status check_gltf_axes(GltfUpAxis up_axis, double unit_scale) {
  if (up_axis != GltfUpAxis::kYUp && up_axis != GltfUpAxis::kZUp)
    return fail(ErrorCode::kOutOfRange, "up_axis", "must be Y-up or Z-up");
  if (!std::isfinite(unit_scale) || !(unit_scale > 0.0))
    return fail(ErrorCode::kOutOfRange, "unit_scale",
                "must be a finite number > 0 (application units per glTF metre), not " + std::to_string(unit_scale));
  return Status();
}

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
  for (std::size_t i = 0; i < animations.size(); ++i)
    if (animations[i].name == name_or_index) return static_cast<int>(i);
  if (name_or_index.empty() || name_or_index.size() > 9) return -1;
  std::size_t v = 0;
  for (char c : name_or_index) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  return v < animations.size() ? static_cast<int>(v) : -1;
}

Result<GltfDocument> read_gltf_memory(std::string_view bytes, const std::string& base_dir, const GltfReadOptions& options) {
  try {
    return read_gltf_impl(bytes, base_dir, options);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kParseError, "", std::string("glTF import failed: ") + e.what());
  } catch (...) {
    return Status(ErrorCode::kParseError, "", "glTF import failed");
  }
}

Result<GltfDocument> read_gltf_file(const std::string& filename, const GltfReadOptions& options) {
  try {
    std::string bytes;
    if (Status s = read_regular_file(filename, options.max_file_bytes, &bytes); !s) return s;
    std::filesystem::path dir = std::filesystem::path(filename).parent_path();
    if (dir.empty()) dir = ".";
    return read_gltf_memory(bytes, dir.string(), options);
  } catch (const std::exception& e) {
    return Status(ErrorCode::kIoError, "", filename + ": " + e.what());
  } catch (...) {
    return Status(ErrorCode::kIoError, "", filename + ": cannot read");
  }
}

}  // namespace pathrail
