// Names of the path enums as the rail file writes them.
#include <string>

#include "pathrail/path/path_kind.hpp"

namespace pathrail {

namespace {
struct KindName {
  PathKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {PathKind::kCatmullRom, "catmull-rom"}, {PathKind::kHermite, "hermite"},
    {PathKind::kBezier, "bezier"},          {PathKind::kBSpline, "bspline"},
    {PathKind::kLinear, "linear"},          {PathKind::kStep, "step"},
};
}  // namespace

const char* path_kind_name(PathKind kind) noexcept {
  for (const KindName& entry : kKindNames)
    if (entry.kind == kind) return entry.name;
  return "unknown";
}

bool parse_path_kind(const std::string& name, PathKind* out) noexcept {
  for (const KindName& entry : kKindNames)
    if (name == entry.name) {
      *out = entry.kind;
      return true;
    }
  return false;
}

const char* end_mode_name(EndMode mode) noexcept {
  return mode == EndMode::kClamp ? "clamp" : "reflect";
}

bool parse_end_mode(const std::string& name, EndMode* out) noexcept {
  if (name == "reflect") {
    *out = EndMode::kReflect;
    return true;
  }
  if (name == "clamp") {
    *out = EndMode::kClamp;
    return true;
  }
  return false;
}

}  // namespace pathrail
