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

Table sample_table(const RailSet& set, std::size_t index, double fps, double start, long long frames,
                   std::optional<double> duration, bool velocity) {
  const BakedRail& rail = set.rails()[index];
  frames = frame_count(rail, fps, frames, duration);
  Table table;
  table.columns = pose_columns(rail);
  if (velocity) table.columns.insert(table.columns.end(), {"vx", "vy", "vz", "wx", "wy", "wz"});
  table.rows.reserve(static_cast<std::size_t>(frames));
  RailCursor cursor;
  for (long long k = 0; k < frames; ++k) {
    const double time = start + static_cast<double>(k) / fps;
    const RailSample s = set.sample(index, time, &cursor, velocity ? SampleFields::kVelocities : SampleFields::kTransform);
    std::vector<double> row = pose_row(rail, k, s);
    if (velocity)
      row.insert(row.end(), {s.velocity.x, s.velocity.y, s.velocity.z, s.angular_velocity.x, s.angular_velocity.y,
                             s.angular_velocity.z});
    table.rows.push_back(std::move(row));
  }
  return table;
}

double marker_distance(const BakedRail& rail, const RailMarker& marker) {
  return resolve_marker_distance(marker, rail.path());
}

std::vector<CrossingRow> crossing_rows(const BakedRail& rail, const RawRail& raw, double fps, double start,
                                       long long frames, std::optional<double> duration) {
  frames = frame_count(rail, fps, frames, duration);
  std::vector<CrossingRow> rows;
  if (rail.markers().size() == 0) return rows;
  // A buffer of at least size() crossings always makes progress (markers.hpp); more saves calls.
  std::vector<MarkerCrossing> buffer(std::max<std::size_t>(64, rail.markers().size()));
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
        rows.push_back(CrossingRow{k, time, c.marker, m.name, c.direction, marker_distance(rail, m)});
      }
      if (q.complete) break;
      from = q.resume_from;
    }
    previous = travel;
  }
  return rows;
}


std::string crossings_to_csv(const std::vector<CrossingRow>& rows) {
  std::string out = "frame,time,marker,name,direction,distance\n";
  for (const CrossingRow& r : rows) {
    out += std::to_string(r.frame) + "," + format_number(r.time) + "," + std::to_string(r.marker) + "," +
           r.name + "," + std::to_string(r.direction) + "," + format_number(r.distance) + "\n";
  }
  return out;
}

std::string crossings_to_json(const std::vector<CrossingRow>& rows) {
  JsonOut j;
  j.begin_object().key("columns").begin_array();
  for (const char* c : {"frame", "time", "marker", "name", "direction", "distance"}) j.value(c);
  j.end_array().key("rows").begin_array();
  for (const CrossingRow& r : rows) {
    j.begin_array().value(r.frame).value(r.time).value(r.marker).value(r.name).value(r.direction).value(r.distance);
    j.end_array();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

}  // namespace pathrail::cli
