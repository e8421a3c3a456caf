// The rows of `pathrail sample` for one rail (docs/cli.md), shared by `sample` and `demo`, and the
// marker crossings met while sampling (`sample --crossings`, an extension).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "pathrail/rail/rail_builder.hpp"

namespace pathrail::cli {

/// How many frames `sample` gives: `frames` when >= 0, else floor(S fps + 1e-9) + 1 with S =
/// `duration` or, without it, the rail's own duration. Usage error past 1e8 frames.
long long frame_count(const BakedRail& rail, double fps, long long frames, std::optional<double> duration);

/// Frame k at time start + k / fps, k = 0 .. frame_count() - 1.
/// Columns frame,time,distance,px,py,pz,qx,qy,qz,qw,sx,sy,sz, then yfov when the rail has a
/// camera, then vx,vy,vz,wx,wy,wz with `velocity`.
Table sample_table(const RailSet& set, std::size_t rail, double fps, double start, long long frames,
                   std::optional<double> duration, bool velocity);

/// `sample --at-distance`: row k is BakedRail::sample_at_distance(distances[k]) (time 0), the
/// columns of sample_table() without velocities.
Table distance_table(const BakedRail& rail, const std::vector<double>& distances);

/// One marker crossing as `sample --crossings` prints it.
struct CrossingRow {
  long long frame = 0;    ///< The frame the rail arrived at the marker by (crossed since frame - 1).
  double time = 0.0;      ///< That frame's time.
  std::size_t marker = 0; ///< Index of the marker in the rail's `markers` list.
  std::string name;
  int direction = 1;      ///< +1 travelling forward along the path, -1 backward.
  double distance = 0.0;  ///< The marker's distance along the path (marker_distance()).
};

/// The marker's distance along the rail's path: its knot's cumulative distance for a `key` marker,
/// else its `distance` (at most L).
double marker_distance(const BakedRail& rail, const RailMarker& marker);

/// The crossings while sampling frames as sample_table() does: the crossings between frame k-1 and
/// frame k (BakedRail::crossed_travel of their travel) are reported at frame k, in travel order;
/// frame 0 reports none (a marker exactly where the rail starts has not been arrived at: the
/// half-open rule of markers.hpp).
std::vector<CrossingRow> crossing_rows(const BakedRail& rail, const RawRail& raw, double fps, double start,
                                       long long frames, std::optional<double> duration);

/// Columns frame,time,marker,name,direction,distance as CSV (a name holding a comma, a quote or a
/// line break is quoted as RFC 4180 does; other names are written as they are) or as
/// {"columns": [...], "rows": [[...], ...]} with the name a JSON string.
std::string crossings_to_csv(const std::vector<CrossingRow>& rows);
std::string crossings_to_json(const std::vector<CrossingRow>& rows);

}  // namespace pathrail::cli
