// Accessor data for animation samplers (gltf_loader.hpp): format rules, extents checked with
// overflow-safe arithmetic, components decoded per the spec (3.11), and sparse substitutions
// (3.6.2.3) over the base data or zeros.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gltf_loader.hpp"

namespace pathrail::gltf_loader {

namespace {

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

// A sparse index (UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, little-endian as glTF is).
std::uint64_t read_index(const unsigned char* p, int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// The accessor's type, component type and normalization against the rule.
Status check_format(const tinygltf::Accessor& acc, const std::string& aname, const std::string& where,
                    const AccessorRule& rule) {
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
  if (format_ok) return Status();
  std::string expected = std::string(type_name(rule.type)) + " float";
  if (rule.allow_normalized_ints) expected += " or normalized byte/unsigned byte/short/unsigned short";
  return fail(ErrorCode::kWrongType, where,
              aname + " is " + type_name(acc.type) + " " + (acc.normalized ? "normalized " : "") + component_name(ct) +
                  ", expected " + expected);
}

// The accessor's bytes: its bufferView and buffer exist, and the view, stride, offset and count
// fit (every sum and product overflow-checked). Decodes the elements into *out.
Status read_view_data(const tinygltf::Model& m, const tinygltf::Accessor& acc, const std::string& aname,
                      std::vector<double>* out) {
  const int ct = acc.componentType;
  const std::uint64_t n = acc.count;
  const std::uint64_t nc = static_cast<std::uint64_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)));
  const std::uint64_t cs = static_cast<std::uint64_t>(component_size(ct));
  const std::uint64_t elem = nc * cs;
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

// A tightly packed block of `count` elements of `elem` bytes at `offset` in bufferView `view_index`
// (sparse indices or values, `where` = "accessors[i].sparse.indices"): the view and its buffer exist
// and the view lies in its buffer, the view has no byteStride (3.6.2.3), the offset is a multiple
// of `align` both in the view and in the buffer (3.6.2.4), and the block fits the view (every sum
// and product overflow-checked). *bytes gets the block's first byte.
Status sparse_block(const tinygltf::Model& m, int view_index, std::uint64_t offset, std::uint64_t count, std::uint64_t elem,
                    std::uint64_t align, const std::string& where, const unsigned char** bytes) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= m.bufferViews.size())
    return fail(ErrorCode::kOutOfRange, where + ".bufferView",
                "bufferView " + std::to_string(view_index) + " does not exist (" + std::to_string(m.bufferViews.size()) +
                    " bufferViews)");
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(view_index)];
  const std::string vname = idx("bufferViews", static_cast<std::size_t>(view_index));
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    return fail(ErrorCode::kOutOfRange, vname + ".buffer", "buffer " + std::to_string(view.buffer) + " does not exist");
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  std::uint64_t view_end = 0;
  if (!checked_add(view.byteOffset, view.byteLength, &view_end) || view_end > data.size())
    return fail(ErrorCode::kOutOfRange, vname, "byteOffset + byteLength runs past the end of its buffer (" +
                                                   std::to_string(data.size()) + " bytes)");
  if (view.byteStride != 0)
    return fail(ErrorCode::kOutOfRange, where + ".bufferView",
                vname + " has byteStride " + std::to_string(view.byteStride) +
                    "; the bufferView of sparse indices or values must not define one (they are tightly packed)");
  std::uint64_t start = 0;
  if (offset % align != 0 || !checked_add(view.byteOffset, offset, &start) || start % align != 0)
    return fail(ErrorCode::kOutOfRange, where + ".byteOffset",
                "byteOffset " + std::to_string(offset) + " (" + std::to_string(start) + " in its buffer) is not a multiple of " +
                    std::to_string(align) + " bytes");
  std::uint64_t size = 0, end = 0;
  if (!checked_mul(count, elem, &size) || !checked_add(offset, size, &end) || end > view.byteLength)
    return fail(ErrorCode::kOutOfRange, where,
                std::to_string(count) + " elements of " + std::to_string(elem) + " bytes from byteOffset " +
                    std::to_string(offset) + " do not fit in " + vname + " (" + std::to_string(view.byteLength) + " bytes)");
  *bytes = data.data() + start;
  return Status();
}

// The sparse substitutions of `acc` (3.6.2.3) applied to its decoded base data `out` (acc.count
// elements: the bufferView's, or zeros): 1 <= sparse.count <= count; indices UNSIGNED_BYTE, SHORT
// or INT, each < count and strictly increasing; values of the accessor's own component type and
// normalization, decoded as the base is. Nothing is written before every index is checked.
Status apply_sparse(const tinygltf::Model& m, const tinygltf::Accessor& acc, const std::string& aname,
                    std::vector<double>* out) {
  const std::string sw = aname + ".sparse";
  const auto& sp = acc.sparse;
  if (sp.count < 1) return fail(ErrorCode::kBadCount, sw + ".count", "count " + std::to_string(sp.count) + " is less than 1");
  const std::uint64_t k = static_cast<std::uint64_t>(sp.count);
  if (k > acc.count)
    return fail(ErrorCode::kBadCount, sw + ".count",
                "count " + std::to_string(k) + " is more than the accessor's count " + std::to_string(acc.count));
  const int ict = sp.indices.componentType;
  if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return fail(ErrorCode::kWrongType, sw + ".indices.componentType",
                "componentType " + std::to_string(ict) + " is not UNSIGNED_BYTE (5121), UNSIGNED_SHORT (5123) or UNSIGNED_INT (5125)");
  if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)  // the pre-pass keeps them in 0 .. 2^31-1
    return fail(ErrorCode::kOutOfRange, sw + (sp.indices.byteOffset < 0 ? ".indices" : ".values") + ".byteOffset",
                "negative byteOffset");
  const std::uint64_t ics = static_cast<std::uint64_t>(component_size(ict));
  const unsigned char* ibytes = nullptr;
  if (Status s = sparse_block(m, sp.indices.bufferView, static_cast<std::uint64_t>(sp.indices.byteOffset), k, ics, ics,
                              sw + ".indices", &ibytes);
      !s)
    return s;
  const std::uint64_t nc = static_cast<std::uint64_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)));
  const std::uint64_t cs = static_cast<std::uint64_t>(component_size(acc.componentType));
  const unsigned char* vbytes = nullptr;
  if (Status s = sparse_block(m, sp.values.bufferView, static_cast<std::uint64_t>(sp.values.byteOffset), k, nc * cs, cs,
                              sw + ".values", &vbytes);
      !s)
    return s;
  // Every index first, so a bad one writes nothing.
  std::uint64_t previous = 0;
  for (std::uint64_t i = 0; i < k; ++i) {
    const std::uint64_t index = read_index(ibytes + i * ics, ict);
    if (index >= acc.count)
      return fail(ErrorCode::kOutOfRange, sw + ".indices",
                  "index " + std::to_string(index) + " at position " + std::to_string(i) + " is not below the accessor's count " +
                      std::to_string(acc.count));
    if (i > 0 && index <= previous)
      return fail(ErrorCode::kNotIncreasing, sw + ".indices",
                  "index " + std::to_string(index) + " at position " + std::to_string(i) + " not increasing (after " +
                      std::to_string(previous) + ")");
    previous = index;
  }
  for (std::uint64_t i = 0; i < k; ++i) {
    const std::uint64_t index = read_index(ibytes + i * ics, ict);
    for (std::uint64_t c = 0; c < nc; ++c)
      (*out)[static_cast<std::size_t>(index * nc + c)] = decode(vbytes + (i * nc + c) * cs, acc.componentType, acc.normalized);
  }
  return Status();
}

}  // namespace

Status read_accessor(const tinygltf::Model& m, int index, const std::string& where, const AccessorRule& rule,
                     std::size_t max_elements, std::vector<double>* out, std::size_t* count,
                     const tinygltf::Accessor** accessor_out) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    return fail(ErrorCode::kOutOfRange, where, "accessor " + std::to_string(index) + " does not exist (" +
                                                   std::to_string(m.accessors.size()) + " accessors)");
  const tinygltf::Accessor& acc = m.accessors[static_cast<std::size_t>(index)];
  if (accessor_out) *accessor_out = &acc;
  const std::string aname = idx("accessors", static_cast<std::size_t>(index));
  if (Status s = check_format(acc, aname, where, rule); !s) return s;
  if (acc.count == 0) return fail(ErrorCode::kBadCount, where, aname + " has count 0");
  if (acc.count > max_elements)
    return fail(ErrorCode::kLimitExceeded, where, aname + " has " + std::to_string(acc.count) + " elements, more than " +
                                                      std::to_string(max_elements));
  *count = acc.count;
  if (acc.bufferView < 0) {  // no bufferView: all zeros (3.6.2.3)
    const std::uint64_t nc = static_cast<std::uint64_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)));
    out->assign(static_cast<std::size_t>(static_cast<std::uint64_t>(acc.count) * nc), 0.0);
  } else if (Status s = read_view_data(m, acc, aname, out); !s) {
    return s;
  }
  return acc.sparse.isSparse ? apply_sparse(m, acc, aname, out) : Status();
}

}  // namespace pathrail::gltf_loader
