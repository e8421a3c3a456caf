// Files for the glTF loader: the importers' shared reader in glTF's words, and the file-system
// sandbox tinygltf 2.7.0 reads external buffers and images through (gltf_loader.hpp).
#include <filesystem>
#include <new>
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
    return !sandboxed(abs_filename, *static_cast<Sandbox*>(user)).empty();
  } catch (...) {
    return false;
  }
}

std::string fs_expand(const std::string& path, void*) { return path; }  // never expand anything

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& filename, void* user) {
  try {
    Sandbox& box = *static_cast<Sandbox*>(user);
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
