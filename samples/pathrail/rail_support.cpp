#include "rail_support.hpp"

namespace pathrail::cli {

std::vector<std::string> unsampled_rail_fields(const RawRail& rail) {
  // Every field of the rail format is sampled by this build. The list stays so that a future field
  // that is read before its sampling lands is reported by `inspect` instead of silently ignored.
  (void)rail;
  return {};
}

}  // namespace pathrail::cli
