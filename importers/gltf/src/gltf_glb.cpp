// The GLB container (gltf_glb.hpp).
#include "gltf_glb.hpp"

#include "pathrail/importers/sax_prepass.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace pathrail::gltf_glb {

namespace {
Status glb_error(ErrorCode code, std::string message) { return Status(code, "glb", std::move(message)); }
std::uint64_t padded(std::uint64_t n) { return (n + 3) / 4 * 4; }
}  // namespace

std::uint32_t read_u32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(u[0]) | (static_cast<std::uint32_t>(u[1]) << 8) |
         (static_cast<std::uint32_t>(u[2]) << 16) | (static_cast<std::uint32_t>(u[3]) << 24);
}

void put_u32(std::string* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

bool is_glb(std::string_view bytes) { return bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic; }

Status split_glb(std::string_view bytes, std::string_view* json_text, std::string_view* bin, bool* has_bin) {
  if (bytes.size() < 20) return glb_error(ErrorCode::kParseError, "shorter than a GLB header and one chunk");
  const std::uint32_t version = read_u32(bytes.data() + 4);
  const std::uint32_t length = read_u32(bytes.data() + 8);
  if (version != 2) return glb_error(ErrorCode::kUnsupported, "version " + std::to_string(version) + ", expected 2");
  if (length != bytes.size())
    return glb_error(ErrorCode::kParseError,
                     "header length " + std::to_string(length) + " but the file has " + std::to_string(bytes.size()) + " bytes");
  const std::uint64_t json_len = read_u32(bytes.data() + 12);
  if (read_u32(bytes.data() + 16) != kChunkJson) return glb_error(ErrorCode::kParseError, "the first chunk is not JSON");
  if (json_len == 0 || 20 + json_len > bytes.size())
    return glb_error(ErrorCode::kParseError, "the JSON chunk's length runs past the end of the file");
  // Spec 4.4.3: every chunk starts and ends on a 4-byte boundary (the JSON chunk padded with
  // spaces; some writers pad it with zeros, which are taken as padding only as the last 1 to 3 bytes).
  if (json_len % 4 != 0)
    return glb_error(ErrorCode::kParseError, "the JSON chunk's length " + std::to_string(json_len) + " is not a multiple of 4");
  std::string_view text = bytes.substr(20, static_cast<std::size_t>(json_len));
  for (int pad = 0; pad < 3 && !text.empty() && text.back() == '\0'; ++pad) text.remove_suffix(1);
  // Any other NUL byte would end nlohmann's reading of the text there: an error at its file offset.
  if (Status s = importers::nul_byte_error(text, 20); !s) return glb_error(ErrorCode::kParseError, "JSON chunk: " + s.message());
  *json_text = text;
  *has_bin = false;
  std::uint64_t pos = 20 + json_len;
  if (pos + 8 <= bytes.size()) {
    const std::uint64_t bin_len = read_u32(bytes.data() + pos);
    const std::uint32_t type = read_u32(bytes.data() + pos + 4);
    if (type == kChunkBin) {
      if (pos + 8 + bin_len > bytes.size())
        return glb_error(ErrorCode::kParseError, "the BIN chunk's length runs past the end of the file");
      if (bin_len % 4 != 0)
        return glb_error(ErrorCode::kParseError, "the BIN chunk's length " + std::to_string(bin_len) + " is not a multiple of 4");
      *bin = bytes.substr(static_cast<std::size_t>(pos + 8), static_cast<std::size_t>(bin_len));
      *has_bin = true;
    }
  }
  return Status();
}

std::uint64_t glb_size(std::uint64_t json_bytes, std::uint64_t bin_bytes, bool has_bin) {
  return 12 + 8 + padded(json_bytes) + (has_bin ? 8 + padded(bin_bytes) : 0);
}

std::string make_glb(std::string_view json_text, std::string_view bin, bool has_bin) {
  std::string j(json_text);
  while (j.size() % 4) j.push_back(' ');
  std::string b(bin);
  while (b.size() % 4) b.push_back('\0');
  std::string out;
  const std::uint64_t total = glb_size(json_text.size(), bin.size(), has_bin);
  out.reserve(static_cast<std::size_t>(total));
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

}  // namespace pathrail::gltf_glb
