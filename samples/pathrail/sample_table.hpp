// The rows of `pathrail sample` for one rail (docs/cli.md), shared by `sample` and `demo`, and the
// marker crossings met while sampling (`sample --crossings`, an extension).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "pathrail/rail/rail_builder.hpp"

namespace pathrail::cli {

/// How many frames `sample` gives: `frames` when >= 0, else floor(S fps + 1e-9) + 1 with S =
/// `duration` or, without it, the rail's own duration. Usage error past 1e8 frames.
long long frame_count(const BakedRail& rail, double fps, long long frames, std::optional<double> duration);

/// Columns frame,time,distance,px,py,pz,qx,qy,qz,qw,sx,sy,sz, then yfov when the rail has a
/// camera, then vx,vy,vz,wx,wy,wz with `velocity`.
std::vector<std::string> sample_columns(const BakedRail& rail, bool velocity);

/// Frame k at time start + k / fps, k = 0 .. frame_count() - 1, handed to `row` as it is computed
/// (nothing is held, so any frame count runs in bounded memory). Columns as sample_columns().
void for_each_sample_row(const RailSet& set, std::size_t rail, double fps, double start, long long frames,
                         std::optional<double> duration, bool velocity,
                         const std::function<void(const std::vector<double>&)>& row);

/// The same rows collected into a table (for output known to be small: `demo`).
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

/// The default of `sample --max-crossings`: the most crossings `sample --crossings` may report.
inline constexpr double kDefaultMaxCrossings = 1e7;

/// An upper bound on the crossings for_each_crossing() reports over the same frames, found from the
/// rail's travel at the frames alone (no crossing is enumerated): a stretch of frames over which
/// travel runs one way for D world units passes each marker at most D / L + 2 times (L the path's
/// length), so the bound is markers x (total travel / L + 2 x the stretches). 0 without markers.
/// So a fast loop rail's laps x markers is refused before the work starts, not after it.
double crossing_bound(const BakedRail& rail, double fps, double start, long long frames);

/// The crossings while sampling frames as for_each_sample_row() does: the crossings between frame
/// k-1 and frame k (BakedRail::crossed_travel of their travel) are handed to `row` at frame k, in
/// travel order; frame 0 reports none (a marker exactly where the rail starts has not been arrived
/// at: the half-open rule of markers.hpp). `frames` as frame_count() gives it.
void for_each_crossing(const BakedRail& rail, const RawRail& raw, double fps, double start, long long frames,
                       const std::function<void(const CrossingRow&)>& row);

/// Columns frame,time,marker,name,direction,distance as one CSV line (names are written as they
/// are: the reader refuses names with commas, quotes or control characters) or as one JSON row
/// [...] with the name a JSON string; the header and the JSON frame come from the TableStream
/// conventions (crossing_columns()).
std::vector<std::string> crossing_columns();
std::string crossing_csv_line(const CrossingRow& r);
std::string crossing_json_row(const CrossingRow& r);

}  // namespace pathrail::cli
