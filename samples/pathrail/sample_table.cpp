#include "sample_table.hpp"

#include <cmath>

namespace pathrail::cli {

Table sample_table(const RailSet& set, std::size_t index, double fps, double start, long long frames,
                   std::optional<double> duration, bool velocity) {
  const BakedRail& rail = set.rails()[index];
  if (frames < 0) {
    const double span = duration.value_or(rail.duration());
    const double last = std::floor(span * fps + 1e-9);
    if (!(last < 1e8)) usage_error("too many frames (more than 1e8)");
    frames = static_cast<long long>(last) + 1;
  }
  if (frames > 100000000) usage_error("too many frames (more than 1e8)");
  Table table;
  table.columns = {"frame", "time", "distance", "px", "py", "pz", "qx", "qy", "qz", "qw", "sx", "sy", "sz"};
  if (rail.has_camera()) table.columns.push_back("yfov");
  if (velocity) table.columns.insert(table.columns.end(), {"vx", "vy", "vz", "wx", "wy", "wz"});
  table.rows.reserve(static_cast<std::size_t>(frames));
  RailCursor cursor;
  for (long long k = 0; k < frames; ++k) {
    const double time = start + static_cast<double>(k) / fps;
    const RailSample s = set.sample(index, time, &cursor);
    const Transform& x = s.transform;
    std::vector<double> row = {static_cast<double>(k), time, s.distance, x.position.x, x.position.y, x.position.z,
                               x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w, x.scale.x, x.scale.y, x.scale.z};
    if (rail.has_camera()) row.push_back(s.yfov);
    if (velocity)
      row.insert(row.end(), {s.velocity.x, s.velocity.y, s.velocity.z, s.angular_velocity.x, s.angular_velocity.y,
                             s.angular_velocity.z});
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace pathrail::cli
