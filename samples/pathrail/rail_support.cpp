#include "rail_support.hpp"

namespace pathrail::cli {

std::vector<std::string> unsampled_rail_fields(const RawRail& rail) {
  std::vector<std::string> fields;
  // Timing and wrap arrive with the arc-length issue, orientation, roll, scale and camera with the
  // sampling issue; until then every rail reports them.
  fields.push_back("timing");
  fields.push_back("wrap");
  fields.push_back("orientation");
  if (!rail.roll.empty()) fields.push_back("roll");
  if (!rail.scale.empty()) fields.push_back("scale");
  if (rail.has_camera) fields.push_back("camera");
  return fields;
}

}  // namespace pathrail::cli
