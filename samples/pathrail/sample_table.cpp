#include "sample_table.hpp"

#include <algorithm>
#include <cmath>

#include "pathrail/rail/key_anchors.hpp"

namespace pathrail::cli {

long long frame_count(const BakedRail& rail, double fps, long long frames, std::optional<double> duration) {
  if (frames < 0) {
    const double span = duration.value_or(rail.duration());
    const double last = std::floor(span * fps + 1e-9);
    if (!(last < 1e8)) usage_error("too many frames (more than 1e8)");
    frames = static_cast<long long>(last) + 1;
  }
  if (frames > 100000000) usage_error("too many frames (more than 1e8)");
  return frames;
}

namespace {

std::vector<std::string> pose_columns(const BakedRail& rail) {
  std::vector<std::string> columns = {"frame", "time", "distance", "px", "py", "pz", "qx", "qy", "qz", "qw", "sx", "sy", "sz"};
  if (rail.has_camera()) columns.push_back("yfov");
  return columns;
}

std::vector<double> pose_row(const BakedRail& rail, long long k, const RailSample& s) {
  const Transform& x = s.transform;
  std::vector<double> row = {static_cast<double>(k), s.time,      s.distance,   x.position.x, x.position.y,
                             x.position.z,            x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w,
                             x.scale.x,               x.scale.y,    x.scale.z};
  if (rail.has_camera()) row.push_back(s.yfov);
  return row;
}

}  // namespace

Table distance_table(const BakedRail& rail, const std::vector<double>& distances) {
  Table table;
  table.columns = pose_columns(rail);
  RailCursor cursor;
  for (std::size_t k = 0; k < distances.size(); ++k)
    table.rows.push_back(pose_row(rail, static_cast<long long>(k), rail.sample_at_distance(distances[k], &cursor)));
  return table;
}

std::vector<std::string> sample_columns(const BakedRail& rail, bool velocity) {
  std::vector<std::string> columns = pose_columns(rail);
  if (velocity) columns.insert(columns.end(), {"vx", "vy", "vz", "wx", "wy", "wz"});
  return columns;
}

void for_each_sample_row(const RailSet& set, std::size_t index, double fps, double start, long long frames,
                         std::optional<double> duration, bool velocity,
                         const std::function<void(const std::vector<double>&)>& emit_row) {
  const BakedRail& rail = set.rails()[index];
  frames = frame_count(rail, fps, frames, duration);
  RailCursor cursor;
  for (long long k = 0; k < frames; ++k) {
    const double time = start + static_cast<double>(k) / fps;
    const RailSample s = set.sample(index, time, &cursor, velocity ? SampleFields::kVelocities : SampleFields::kTransform);
    std::vector<double> row = pose_row(rail, k, s);
    if (velocity)
      row.insert(row.end(), {s.velocity.x, s.velocity.y, s.velocity.z, s.angular_velocity.x, s.angular_velocity.y,
                             s.angular_velocity.z});
    emit_row(row);
  }
}

Table sample_table(const RailSet& set, std::size_t index, double fps, double start, long long frames,
                   std::optional<double> duration, bool velocity) {
  Table table;
  table.columns = sample_columns(set.rails()[index], velocity);
  for_each_sample_row(set, index, fps, start, frames, duration, velocity,
                      [&](const std::vector<double>& row) { table.rows.push_back(row); });
  return table;
}

double marker_distance(const BakedRail& rail, const RailMarker& marker) {
  return resolve_marker_distance(marker, rail.path());
}

double crossing_bound(const BakedRail& rail, double fps, double start, long long frames) {
  const double markers = static_cast<double>(rail.markers().size());
  if (markers == 0.0 || frames < 2) return 0.0;
  const double length = rail.path().length();
  double total = 0.0;  // travel over all frames, world units
  double stretches = 1.0;
  int direction = 0;  // of the current stretch: +1, -1, or 0 before the first move
  double previous = rail.travel(start);
  for (long long k = 1; k < frames; ++k) {
    const double travel = rail.travel(start + static_cast<double>(k) / fps);
    const double step = travel - previous;
    previous = travel;
    if (!(step != 0.0)) continue;  // no move (NaN travel crosses nothing)
    const int d = step > 0.0 ? 1 : -1;
    if (direction != 0 && d != direction) stretches += 1.0;
    direction = d;
    total += std::fabs(step);
  }
  const double laps = length > 0.0 ? total / length : 0.0;
  return markers * (laps + 2.0 * stretches);
}

void for_each_crossing(const BakedRail& rail, const RawRail& raw, double fps, double start, long long frames,
                       const std::function<void(const CrossingRow&)>& emit_row) {
  if (rail.markers().size() == 0) return;
  // A buffer of at least size() crossings always makes progress (markers.hpp); more saves calls.
  std::vector<MarkerCrossing> buffer(std::max<std::size_t>(64, rail.markers().size()));
  CrossingRow row;
  double previous = rail.travel(start);
  for (long long k = 1; k < frames; ++k) {
    const double time = start + static_cast<double>(k) / fps;
    const double travel = rail.travel(time);
    double from = previous;
    for (;;) {
      const CrossingQuery q = rail.crossed_travel(from, travel, buffer.data(), buffer.size());
      for (std::size_t i = 0; i < q.count; ++i) {
        const MarkerCrossing& c = buffer[i];
        const RailMarker& m = raw.markers[c.marker];
        row.frame = k;
        row.time = time;
        row.marker = c.marker;
        row.name = m.name;
        row.direction = c.direction;
        row.distance = marker_distance(rail, m);
        emit_row(row);
      }
      if (q.complete) break;
      from = q.resume_from;
    }
    previous = travel;
  }
}

std::vector<std::string> crossing_columns() { return {"frame", "time", "marker", "name", "direction", "distance"}; }

std::string crossing_csv_line(const CrossingRow& r) {
  return std::to_string(r.frame) + "," + format_number(r.time) + "," + std::to_string(r.marker) + "," + r.name + "," +
         std::to_string(r.direction) + "," + format_number(r.distance) + "\n";
}

std::string crossing_json_row(const CrossingRow& r) {
  JsonOut j;
  j.begin_array().value(r.frame).value(r.time).value(r.marker).value(r.name).value(r.direction).value(r.distance);
  j.end_array();
  return j.str();
}

}  // namespace pathrail::cli
