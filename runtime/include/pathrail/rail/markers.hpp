// Markers: named points at distances along a path, and the query "which markers did the rail pass
// between the last frame and this one", modelled on ozz-animation's TrackTriggeringJob.
//
// Travel is given as *unwrapped* distance: a rail that has gone round a closed loop of length L
// twice and a half is at 2.5 L, not 0.5 L, and one that runs backwards has a decreasing value. So a
// frame may cover several laps, reverse travel, and (with crossed_ping_pong) a turn. A marker at
// distance m of a closed path sits at every m + k L (k any integer); on an open path only at m.
//
// Half-open rule: a marker fires when the rail *arrives* at it, not when it leaves it:
//   forward travel (to > from) fires markers at positions in (from, to];
//   backward travel (to < from) fires markers at positions in [to, from);
//   no travel (to == from) fires nothing.
// So splitting one interval into any number of steps fires exactly the same markers in the same
// order (positions are the fixed doubles m + k * L, compared exactly), a marker exactly at a step's
// end fires once, and a marker at a closed path's seam (distance 0 or L, stored as 0) fires once per
// pass. Nothing here allocates or throws after building; queries are const and thread-safe.
//
// A rail file's `markers` are built into each BakedRail (BakedRail::markers()), which also turns
// rail time into this unwrapped travel by its wrap mode (BakedRail::travel, BakedRail::crossed).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/core/status.hpp"

namespace pathrail {

/// One marker as authored.
struct Marker {
  /// Any name (need not be unique; reported back by index).
  std::string name;
  /// Distance along the path in world units, in [0, length]; on a closed path `length` is the seam
  /// and is stored as 0.
  double distance = 0.0;
};

/// One marker crossed during a query.
struct MarkerCrossing {
  /// Index of the marker in the list given to build_markers().
  std::size_t marker = 0;
  /// Unwrapped distance at which it was crossed (m + k * L on a closed path; m on an open one).
  double position = 0.0;
  /// +1 when crossed travelling forward (increasing distance), -1 backward.
  int direction = 1;
};

/// The outcome of a crossing query.
struct CrossingQuery {
  /// Crossings written to the caller's array, in travel order.
  std::size_t count = 0;
  /// False when the array filled up before the interval's end: call again with from = resume_from
  /// (and the same to) to get the rest; nothing is lost or repeated. Crossings at one position are
  /// never split across calls, so a capacity of at least MarkerSet::size() always makes progress.
  bool complete = true;
  /// Where to continue from when not complete (the position of the last crossing written).
  double resume_from = 0.0;
};

/// Markers of one path, sorted by distance (ties keep their input order).
class MarkerSet {
 public:
  /// An empty set on a zero-length open path.
  MarkerSet() = default;

  /// The path length in world units and whether the path is closed, as built.
  double length() const noexcept { return length_; }
  bool closed() const noexcept { return closed_; }
  /// Number of markers.
  std::size_t size() const noexcept { return markers_.size(); }
  /// Marker `index` (input order); asserts index < size().
  const Marker& marker(std::size_t index) const noexcept;

  /// The markers crossed travelling from unwrapped distance `from` to `to` (world units), in travel
  /// order, under the half-open rule above, written to out[0 .. capacity); see CrossingQuery.
  /// An open path's markers fire at their distance only (travel outside [0, length] crosses
  /// nothing more). Non-finite from or to cross nothing. No allocation.
  CrossingQuery crossed(double from, double to, MarkerCrossing* out, std::size_t capacity) const noexcept;

  /// The same for a ping-pong rail, given as its unwrapped phase distance s (world units; the rail
  /// is at position L - |L - (s mod 2L)|, i.e. forward during [0, L), back during [L, 2L), ...):
  /// splits [from, to] at the turns k L and reports forward and backward crossings in travel order.
  /// A marker exactly at a turn (0 or L) fires once per turn. Works for open and closed paths
  /// (positions reported are in [0, L]). `resume_from`, when not complete, is a phase distance.
  CrossingQuery crossed_ping_pong(double from, double to, MarkerCrossing* out, std::size_t capacity) const noexcept;

 private:
  friend Result<MarkerSet> build_markers(double length, bool closed, std::vector<Marker> markers);
  struct Sorted {
    double distance;
    std::size_t index;
  };
  std::vector<Marker> markers_;
  std::vector<Sorted> sorted_;
  double length_ = 0.0;
  bool closed_ = false;
};

/// Builds a marker set for a path of this length (world units, finite, >= 0) and closedness.
/// Fails with kNotFinite (location "markers/i") for a non-finite distance, kOutOfRange for a distance
/// outside [0, length] or a bad length, and kUnsupported for markers on a zero-length closed path.
Result<MarkerSet> build_markers(double length, bool closed, std::vector<Marker> markers);
/// The same for a baked path (its length() and closed()).
Result<MarkerSet> build_markers(const BakedPath& path, std::vector<Marker> markers);
/// A marker at knot `key` of `path` (its cumulative distance); asserts key <= segment_count().
Marker marker_at_key(const BakedPath& path, std::size_t key, std::string name);

}  // namespace pathrail
