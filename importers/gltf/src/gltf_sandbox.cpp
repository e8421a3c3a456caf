// Files for the glTF loader: the importers' shared reader in glTF's words, the file-system
// sandbox tinygltf 2.7.0 reads external buffers through, and every uri resolved and budgeted
// before tinygltf reads anything (gltf_loader.hpp).
#include <cstdint>
#include <filesystem>
#include <new>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "gltf_loader.hpp"
#include "pathrail/importers/file_read.hpp"

namespace pathrail::gltf_loader {

namespace {

// A file-level error in glTF's words, located at the file (pathrail/import.hpp).
Status file_error(const std::string& filename, const importers::FileReadError& e, std::size_t cap) {
  using Kind = importers::FileReadError::Kind;
  const auto located = [&](ErrorCode code, std::string message) {
    return importers::file_status(code, filename, std::move(message));
  };
  switch (e.kind) {
    case Kind::kNone: break;
    case Kind::kOpen: return located(ErrorCode::kIoError, "cannot open: " + importers::system_reason(e.system_error));
    case Kind::kStat:
    case Kind::kNotRegular: return located(ErrorCode::kIoError, "not a regular file");
    case Kind::kTooLarge:
      return located(ErrorCode::kLimitExceeded,
                     std::to_string(e.size) + " bytes, more than the limit of " + std::to_string(cap));
    case Kind::kGrew:
      return located(ErrorCode::kLimitExceeded,
                     "grew to more than the limit of " + std::to_string(cap) + " bytes while being read");
    case Kind::kRead: return located(ErrorCode::kIoError, "read failed");
    case Kind::kOutOfMemory: return located(ErrorCode::kIoError, std::bad_alloc().what());
  }
  return Status();
}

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
    const Sandbox& box = *static_cast<Sandbox*>(user);
    if (box.unread.count(abs_filename)) return true;  // an image: never read (fs_read)
    return !sandboxed(abs_filename, box).empty();
  } catch (...) {
    return false;
  }
}

std::string fs_expand(const std::string& path, void*) { return path; }  // never expand anything

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& filename, void* user) {
  try {
    Sandbox& box = *static_cast<Sandbox*>(user);
    if (box.unread.count(filename)) {  // images are never decoded: one placeholder byte
      out->assign(1, 0);
      return true;
    }
    const std::string canon = sandboxed(filename, box);
    if (canon.empty()) {
      if (err) *err += "refused to read '" + filename + "' (outside the asset folder, or not a regular file)\n";
      return false;
    }
    std::string bytes;
    const importers::FileReadError e = importers::read_regular_file(canon, box.max_bytes, &bytes);
    if (e.kind == importers::FileReadError::Kind::kOutOfMemory) throw std::bad_alloc();
    const Status s = e.failed() ? file_error(canon, e, box.max_bytes) : Status();
    if (s.code() == ErrorCode::kLimitExceeded && box.limit_error.ok()) {
      box.limit_error = s;
      box.limit_file = filename;
    }
    if (!s) {
      if (err) *err += s.to_string() + "\n";
      return false;
    }
    box.total_read += bytes.size();
    if (box.total_read > box.max_total_bytes) {  // a file that grew since check_external_uris
      if (box.limit_error.ok()) {
        box.limit_error = importers::file_status(
            ErrorCode::kLimitExceeded, canon,
            "external files and data: URIs total more than the limit of " + std::to_string(box.max_total_bytes) + " bytes");
        box.limit_file = filename;
      }
      if (err) *err += box.limit_error.to_string() + "\n";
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

}  // namespace

Status read_file(const std::string& filename, std::size_t cap, std::string* out) {
  const importers::FileReadError e = importers::read_regular_file(filename, cap, out);
  return e.failed() ? file_error(filename, e, cap) : Status();
}

Sandbox make_sandbox(const std::string& base_dir, const GltfReadOptions& options) {
  Sandbox box;
  box.max_bytes = options.max_external_bytes;
  box.max_total_bytes = options.max_total_external_bytes;
  if (options.allow_external_files && !base_dir.empty()) {
    std::error_code ec;
    box.root = std::filesystem::canonical(base_dir, ec);
    if (ec) box.root.clear();
  }
  return box;
}

tinygltf::FsCallbacks sandbox_callbacks(Sandbox* box) { return {fs_file_exists, fs_expand, fs_read, fs_write, box}; }

bool noop_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                       void*) {
  return true;
}

namespace {

// dlib::urldecode as tinygltf 2.7.0 applies it to a uri before looking for the file.
std::string url_decode(const std::string& s) {
  const auto hex = [](unsigned char c) -> unsigned char {
    if (c >= '0' && c <= '9') return static_cast<unsigned char>(c - '0');
    if (c >= 'a' && c <= 'f') return static_cast<unsigned char>(c - 'a' + 10);
    if (c >= 'A' && c <= 'F') return static_cast<unsigned char>(c - 'A' + 10);
    return 0;
  };
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && s.size() > i + 2) {
      out += static_cast<char>((hex(static_cast<unsigned char>(s[i + 1])) << 4) | hex(static_cast<unsigned char>(s[i + 2])));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// tinygltf 2.7.0's JoinPath(base, file), so the names here are the ones its callbacks get.
std::string join_path(const std::string& base, const std::string& file) {
  if (base.empty()) return file;
  return base.back() == '/' ? base + file : base + "/" + file;
}

// Why `path` (named `name` in the file) is not a readable file in the sandbox.
std::string refusal(const std::string& path, const std::string& name, const Sandbox& box) {
  if (box.root.empty()) return "external files are not allowed here: " + name;
  for (const auto& part : std::filesystem::path(name))
    if (part == "..") return "refused: " + name + " climbs out of the asset folder ('..')";
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "file not found: " + name;
  const std::filesystem::path canon = std::filesystem::canonical(path, ec);
  if (!ec) {
    auto r = box.root.begin();
    auto c = canon.begin();
    for (; r != box.root.end(); ++r, ++c)
      if (c == canon.end() || *r != *c) return "refused: " + name + " resolves outside the asset folder";
  }
  if (!std::filesystem::is_regular_file(st)) return "not a regular file: " + name;
  return "refused: " + name;
}

// Bytes a data: URI decodes to (base64 from the text's length; else the payload's length).
std::uint64_t data_uri_size(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  const std::string_view payload = std::string_view(uri).substr(comma + 1);
  const bool base64 = comma >= 7 && uri.compare(comma - 7, 7, ";base64") == 0;
  bool valid = false;
  return base64 ? base64_decoded_size(payload, &valid) : payload.size();
}

}  // namespace

Status check_external_uris(const json& doc, Sandbox* box, ImportReport* report) {
  std::uint64_t total = 0;
  std::set<std::string> buffer_files;
  const std::string dir = box->root.string();
  const auto over_total = [&](const std::string& where, const std::string& what, std::uint64_t size) {
    return fail(ErrorCode::kLimitExceeded, where,
                what + " (" + std::to_string(size) + " bytes) brings the external files and data: URIs to " +
                    std::to_string(total) + " bytes, more than the total limit of " + std::to_string(box->max_total_bytes));
  };
  for (const char* array : {"buffers", "images"}) {
    const bool buffer = std::string(array) == "buffers";
    const auto it = doc.find(array);
    if (it == doc.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string& uri = item["uri"].get_ref<const std::string&>();
      const std::string where = idx(array, i) + ".uri";
      if (uri.rfind("data:", 0) == 0) {
        const std::uint64_t size = data_uri_size(uri);
        total += size;
        if (total > box->max_total_bytes) return over_total(where, "the data: URI", size);
        continue;
      }
      const std::string name = url_decode(uri);
      const std::string path = join_path(dir, name);
      const std::string canon = box->root.empty() || name.empty() ? std::string() : sandboxed(path, *box);
      if (canon.empty()) {
        const std::string why = name.empty() ? std::string("file not found: the uri is empty") : refusal(path, name, *box);
        if (buffer) return fail(ErrorCode::kIoError, where, why);
        report->warn(where, why + " (images are not read; ignored)");
      }
      if (!buffer) {  // images are never decoded: tinygltf is given a placeholder, nothing is read
        if (!buffer_files.count(path)) box->unread.insert(path);
        continue;
      }
      std::error_code ec;
      const std::uint64_t size = std::filesystem::file_size(canon, ec);
      if (ec) return fail(ErrorCode::kIoError, where, "cannot read " + name + ": " + ec.message());
      if (size > box->max_bytes)
        return fail(ErrorCode::kLimitExceeded, where,
                    name + ": " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(box->max_bytes));
      const json& length = item.contains("byteLength") ? item["byteLength"] : json();
      if (length.is_number_unsigned() && length.get<std::uint64_t>() != size)
        return fail(ErrorCode::kBadCount, idx(array, i) + ".byteLength",
                    "byteLength " + length.dump() + " but " + name + " has " + std::to_string(size) + " bytes");
      total += size;
      if (total > box->max_total_bytes) return over_total(where, name, size);
      buffer_files.insert(path);
    }
  }
  return Status();
}

Status external_limit_error(const json& doc, const Sandbox& box) {
  for (const char* array : {"buffers", "images"}) {
    const auto it = doc.find(array);
    if (it == doc.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string& uri = item["uri"].get_ref<const std::string&>();
      const std::string& file = box.limit_file;
      // The referring object is the location; the file it names stays in the message.
      if (!uri.empty() && file.size() >= uri.size() && file.compare(file.size() - uri.size(), uri.size(), uri) == 0)
        return fail(ErrorCode::kLimitExceeded, idx(array, i) + ".uri", box.limit_error.to_string());
    }
  }
  return box.limit_error;
}

}  // namespace pathrail::gltf_loader
