// Accessor data for animation samplers (gltf_loader.hpp): format rules, extents checked with
// overflow-safe arithmetic, and components decoded per the spec (3.11).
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
  if (acc.sparse.isSparse) return fail(ErrorCode::kUnsupported, where, aname + " is sparse (not supported for animation data)");
  if (acc.count == 0) return fail(ErrorCode::kBadCount, where, aname + " has count 0");
  if (acc.count > max_elements)
    return fail(ErrorCode::kLimitExceeded, where, aname + " has " + std::to_string(acc.count) + " elements, more than " +
                                                      std::to_string(max_elements));
  *count = acc.count;
  if (acc.bufferView < 0) {  // no bufferView: all zeros (3.6.2.3)
    const std::uint64_t nc = static_cast<std::uint64_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)));
    out->assign(static_cast<std::size_t>(static_cast<std::uint64_t>(acc.count) * nc), 0.0);
    return Status();
  }
  return read_view_data(m, acc, aname, out);
}

}  // namespace pathrail::gltf_loader
