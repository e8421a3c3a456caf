// Private to pathrail::gltf: the GLB container (spec 4.4), read by the loader and written by the
// exporter (gltf_glb.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "pathrail/core/status.hpp"

namespace pathrail::gltf_glb {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

/// Little-endian 32-bit read and append.
std::uint32_t read_u32(const char* p);
void put_u32(std::string* out, std::uint32_t v);

/// True when `bytes` start with the GLB magic.
bool is_glb(std::string_view bytes);

/// Splits a GLB into its JSON chunk and (when present) its BIN chunk, checking the header's
/// version and length and each chunk's extent and 4-byte alignment; errors are located at "glb".
Status split_glb(std::string_view bytes, std::string_view* json_text, std::string_view* bin, bool* has_bin);

/// Bytes of the GLB make_glb writes: header, the JSON chunk padded to 4 bytes, and the BIN chunk
/// padded to 4 bytes when has_bin.
std::uint64_t glb_size(std::uint64_t json_bytes, std::uint64_t bin_bytes, bool has_bin);

/// A GLB of version 2: the JSON padded with spaces, the BIN chunk (when has_bin) with zeros. The
/// caller checks that glb_size fits 32 bits.
std::string make_glb(std::string_view json_text, std::string_view bin, bool has_bin);

}  // namespace pathrail::gltf_glb
