#include "pathrail/tools/path_editor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace pathrail {

namespace {

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string at(const char* what, std::size_t i) { return std::string("edit: ") + what + " " + std::to_string(i); }

Status bad(ErrorCode code, const char* what, std::size_t i, const std::string& why) {
  return Status(code, "", at(what, i) + ": " + why);
}

// Whether segment i of this kind reads points i - 1 .. i + 2 (else only its own end points).
bool reads_neighbours(const RawPath& raw) {
  return raw.kind == PathKind::kCatmullRom || raw.kind == PathKind::kBSpline ||
         (raw.kind == PathKind::kHermite && raw.tangents.empty() && raw.in_tangents.empty());
}

// Below this many segments an edit simply rebuilds: windows could overlap across a closed seam.
constexpr std::size_t kSmallPath = 8;

}  // namespace

Result<PathEditor> PathEditor::create(RawPath raw, const BuildOptions& options) {
  Result<BakedPath> baked = build_path(raw, options);
  if (!baked) return baked.status();
  PathEditor e;
  e.options_ = options;
  e.path_ = std::make_shared<const BakedPath>(std::move(baked).value());
  e.frames_ = make_frame_table(*e.path_);
  e.raw_ = std::move(raw);
  return e;
}

Status PathEditor::commit_changes(const SegmentChange* changes, std::size_t count, const char* what, const Undo& undo) {
  std::shared_ptr<const BakedPath> path = path_;
  std::size_t rebaked = 0;
  for (std::size_t c = 0; c < count; ++c) {
    Result<BakedPath> next = rebuild_path(*path, raw_, changes[c], options_);
    if (!next) {
      undo(raw_);
      return Status(next.status().code(), next.status().location(), std::string("edit: ") + what + ": " + next.status().message());
    }
    path = std::make_shared<const BakedPath>(std::move(next).value());
    rebaked += changes[c].inserted;
  }
  // Frames for the final path, window by window (each call re-transports its window only).
  auto frames = std::make_shared<RotationMinimizingFrames>(
      RotationMinimizingFrames::edited(*frames_, *path, changes[0].first, changes[0].removed, changes[0].inserted));
  for (std::size_t c = 1; c < count; ++c)
    *frames = RotationMinimizingFrames::edited(*frames, *path, changes[c].first, changes[c].removed, changes[c].inserted);
  path_ = std::move(path);
  frames_ = std::move(frames);
  last_rebaked_ = rebaked;
  return Status();
}

Status PathEditor::rebuild_all(const char* what, const Undo& undo) {
  Result<BakedPath> baked = build_path(raw_, options_);
  if (!baked) {
    undo(raw_);
    return Status(baked.status().code(), baked.status().location(), std::string("edit: ") + what + ": " + baked.status().message());
  }
  path_ = std::make_shared<const BakedPath>(std::move(baked).value());
  frames_ = make_frame_table(*path_);
  last_rebaked_ = raw_.segment_count();
  return Status();
}

Status PathEditor::commit(std::ptrdiff_t index, int delta, const char* what, const Undo& undo) {
  const std::size_t n_new = raw_.segment_count();
  const std::size_t n_old = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(n_new) - delta);
  if (n_old < kSmallPath || n_new < kSmallPath) return rebuild_all(what, undo);
  // The segments that read the point (in the numbering where it exists: new for an insert, old
  // for a remove): i - 2 .. i + 1 or i - 1 .. i.
  const std::ptrdiff_t reach = reads_neighbours(raw_) ? 2 : 1;
  const std::ptrdiff_t lo_a = index - reach, hi_a = index + reach;
  const std::ptrdiff_t n_ref = static_cast<std::ptrdiff_t>(delta < 0 ? n_old : n_new);
  const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(lo_a, 0), hi = std::min(hi_a, n_ref);
  const std::size_t len = static_cast<std::size_t>(hi - lo);
  SegmentChange changes[3];
  std::size_t count = 1;
  changes[0].first = static_cast<std::size_t>(lo);
  changes[0].removed = delta > 0 ? len - 1 : len;
  changes[0].inserted = delta < 0 ? len - 1 : len;
  if (raw_.closed) {
    // The part of the window past the seam, in the final numbering (count-neutral).
    const std::ptrdiff_t n_final = static_cast<std::ptrdiff_t>(n_new);
    if (lo_a < 0) changes[count++] = {static_cast<std::size_t>(n_final + lo_a), static_cast<std::size_t>(-lo_a),
                                      static_cast<std::size_t>(-lo_a)};
    if (hi_a > n_ref) changes[count++] = {0, static_cast<std::size_t>(hi_a - n_ref), static_cast<std::size_t>(hi_a - n_ref)};
  }
  return commit_changes(changes, count, what, undo);
}

namespace {

// Catmull-Rom with alpha > 0 and no times refuses equal neighbours (a zero knot spacing).
bool needs_distinct_neighbours(const RawPath& raw) {
  return raw.kind == PathKind::kCatmullRom && raw.alpha > 0.0 && raw.times.empty();
}

Status check_point(const RawPath& raw, const char* what, std::size_t i, const glm::dvec3& p) {
  if (!finite3(p)) return bad(ErrorCode::kNotFinite, what, i, "coordinates must be finite numbers");
  if (raw.dimensions == 2 && p.z != 0.0) return bad(ErrorCode::kOutOfRange, what, i, "a 2D path's points have z = 0");
  return Status();
}

// Points a and b of `raw` (indices, wrapping on a closed path) must differ where the kind needs it.
Status check_distinct(const RawPath& raw, const char* what, std::size_t i, std::size_t a, std::size_t b) {
  if (!needs_distinct_neighbours(raw)) return Status();
  const std::size_t n = raw.points.size();
  if (raw.points[a % n] == raw.points[b % n])
    return bad(ErrorCode::kRepeatedPoint, what, i, "repeats a neighbouring point: with alpha > 0 the knot spacing would be zero");
  return Status();
}

// Point i of `raw` must differ from the points before and after it (where there are such).
Status check_distinct_neighbours(const RawPath& raw, const char* what, std::size_t i) {
  const std::size_t n = raw.points.size();
  Status s;
  if (i > 0 || raw.closed) s = check_distinct(raw, what, i, i + n - 1, i);
  if (s && (i + 1 < n || raw.closed)) s = check_distinct(raw, what, i, i, i + 1);
  return s;
}

}  // namespace

namespace {

// An undo that puts the whole raw path back (the Bézier edits, which move several points).
PathEditor::Undo restore(RawPath before) {
  return [before = std::move(before)](RawPath& raw) { raw = before; };
}

}  // namespace

Status PathEditor::move_point(std::size_t i, const glm::dvec3& p) {
  const char* what = "move point";
  const std::size_t n = raw_.points.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " points");
  if (Status s = check_point(raw_, what, i, p); !s) return s;
  const glm::dvec3 old = raw_.points[i];
  const Undo undo = [i, old](RawPath& raw) { raw.points[i] = old; };
  raw_.points[i] = p;
  if (Status distinct = check_distinct_neighbours(raw_, what, i); !distinct) {
    undo(raw_);
    return distinct;
  }
  if (raw_.kind == PathKind::kBezier) {
    // Control point i belongs to segment i / 3, and an anchor (i % 3 == 0) to the one before too.
    const std::size_t segments = raw_.segment_count();
    const std::size_t s = std::min(i / 3, segments - 1);
    const std::size_t first = i % 3 == 0 && i > 0 ? i / 3 - 1 : s;
    const std::size_t last = i % 3 == 0 ? std::min(i / 3, segments - 1) : s;
    if (segments < kSmallPath || (raw_.closed && i == 0)) return rebuild_all(what, undo);
    const SegmentChange change{first, last - first + 1, last - first + 1};
    return commit_changes(&change, 1, what, undo);
  }
  return commit(static_cast<std::ptrdiff_t>(i), 0, what, undo);
}

Status PathEditor::set_tangent_in(std::vector<glm::dvec3> RawPath::*field, const char* field_name, const char* what,
                                  std::size_t i, const glm::dvec3& tangent) {
  const std::vector<glm::dvec3>& list = raw_.*field;
  if (raw_.kind != PathKind::kHermite || list.empty())
    return bad(ErrorCode::kUnsupported, what, i, std::string("the path has no `") + field_name + "` (a hermite path's)");
  if (i >= list.size()) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(list.size()) + " " + field_name);
  if (!finite3(tangent)) return bad(ErrorCode::kNotFinite, what, i, "tangents must be finite");
  const glm::dvec3 old = list[i];
  (raw_.*field)[i] = tangent;
  return commit(static_cast<std::ptrdiff_t>(i), 0, what, [field, i, old](RawPath& raw) { (raw.*field)[i] = old; });
}

Status PathEditor::set_tangent(std::size_t i, const glm::dvec3& tangent) {
  return set_tangent_in(&RawPath::tangents, "tangents", "set tangent", i, tangent);
}

Status PathEditor::set_in_tangent(std::size_t i, const glm::dvec3& tangent) {
  return set_tangent_in(&RawPath::in_tangents, "in_tangents", "set in tangent", i, tangent);
}

Status PathEditor::set_out_tangent(std::size_t i, const glm::dvec3& tangent) {
  return set_tangent_in(&RawPath::out_tangents, "out_tangents", "set out tangent", i, tangent);
}

Status PathEditor::set_time(std::size_t i, double time) {
  const char* what = "set time";
  if (raw_.times.empty()) return bad(ErrorCode::kUnsupported, what, i, "the path has no times");
  const std::size_t n = raw_.times.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " times");
  if (!std::isfinite(time)) return bad(ErrorCode::kNotFinite, what, i, "times must be finite");
  if ((i > 0 && !(time > raw_.times[i - 1])) || (i + 1 < n && !(time < raw_.times[i + 1])))
    return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: keep it between its neighbours");
  const double old = raw_.times[i];
  raw_.times[i] = time;
  // A step or linear path's segments do not read times, but the time steps are checked per segment.
  return commit(static_cast<std::ptrdiff_t>(std::min(i, raw_.segment_count())), 0, what,
                [i, old](RawPath& raw) { raw.times[i] = old; });
}

Status PathEditor::remove_bezier_anchor(std::size_t i) {
  const char* what = "remove point";
  // Anchor i and its two handles; the neighbouring segments merge (keeping their outer handles).
  const std::size_t n = raw_.segment_count();
  const std::size_t knots = raw_.closed ? n : n + 1;
  if (i >= knots) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(knots) + " anchors");
  if (raw_.points.size() < raw_.minimum_points() + 3)
    return bad(ErrorCode::kTooFewPoints, what, i, "a bezier path keeps at least one segment");
  const Undo undo = restore(raw_);
  std::vector<glm::dvec3>& points = raw_.points;
  std::vector<double>& times = raw_.times;
  if (raw_.closed && i == 0) {
    // The loop now starts at anchor 1: drop anchor 0 and its handles, then move anchor 1's
    // in-handle (now the first point) to the end, where the loop closes.
    points.erase(points.begin(), points.begin() + 2);
    points.pop_back();
    std::rotate(points.begin(), points.begin() + 1, points.end());
    if (!times.empty()) {
      const double first_interval = times[1] - times[0];
      times.erase(times.begin());
      times.back() += first_interval;
    }
    return rebuild_all(what, undo);  // the loop's start moved: a full rebuild
  }
  const bool last = !raw_.closed && i + 1 == knots;
  const std::size_t from = i == 0 ? 0 : last ? 3 * i - 2 : 3 * i - 1;
  points.erase(points.begin() + static_cast<std::ptrdiff_t>(from), points.begin() + static_cast<std::ptrdiff_t>(from + 3));
  if (!times.empty()) times.erase(times.begin() + static_cast<std::ptrdiff_t>(i));
  if (n < kSmallPath) return rebuild_all(what, undo);
  const bool end = i == 0 || last;  // the first or last segment goes; else two merge into one
  const SegmentChange change{i == 0 ? 0 : i - 1, end ? 1u : 2u, end ? 0u : 1u};
  return commit_changes(&change, 1, what, undo);
}

Status PathEditor::remove_point(std::size_t i) {
  const char* what = "remove point";
  if (raw_.kind == PathKind::kBezier) return remove_bezier_anchor(i);
  const std::size_t n = raw_.points.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " points");
  if (n <= raw_.minimum_points())
    return bad(ErrorCode::kTooFewPoints, what, i,
               std::string("a ") + path_kind_name(raw_.kind) + " path needs at least " +
                   std::to_string(raw_.minimum_points()) + " points");
  // What the point takes with it, to put back if the edit fails.
  struct Removed {
    glm::dvec3 point, tangent, in, out;
    double time = 0.0;
  } removed;
  const auto take = [i](auto& v, auto* out) {
    if (v.empty()) return;
    *out = v[i];
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  };
  take(raw_.points, &removed.point);
  take(raw_.tangents, &removed.tangent);
  take(raw_.in_tangents, &removed.in);
  take(raw_.out_tangents, &removed.out);
  take(raw_.times, &removed.time);
  const Undo undo = [i, removed](RawPath& raw) {
    const auto put = [i](auto& v, const auto& value) { v.insert(v.begin() + static_cast<std::ptrdiff_t>(i), value); };
    put(raw.points, removed.point);
    if (!raw.tangents.empty()) put(raw.tangents, removed.tangent);
    if (!raw.in_tangents.empty()) put(raw.in_tangents, removed.in);
    if (!raw.out_tangents.empty()) put(raw.out_tangents, removed.out);
    if (!raw.times.empty()) put(raw.times, removed.time);
  };
  if (i > 0 && (i < raw_.points.size() || raw_.closed))
    if (Status s = check_distinct(raw_, what, i, i - 1 + raw_.points.size(), i); !s) {
      undo(raw_);
      return s;
    }
  return commit(static_cast<std::ptrdiff_t>(i), -1, what, undo);
}

Status PathEditor::insert_bezier_anchor(std::size_t i, const glm::dvec3& p, double time) {
  const char* what = "insert point";
  const std::size_t n = raw_.segment_count();
  const std::size_t knots = raw_.closed ? n : n + 1;
  if (i == 0 || i >= (raw_.closed ? knots + 1 : knots))
    return bad(ErrorCode::kOutOfRange, what, i,
               "a new anchor goes between two anchors: 1 .. " + std::to_string(raw_.closed ? knots : knots - 1));
  double t = time;
  if (!raw_.times.empty()) {
    if (std::isnan(t)) t = 0.5 * (raw_.times[i - 1] + raw_.times[i]);
    if (!(t > raw_.times[i - 1] && t < raw_.times[i]))
      return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: the new time goes between its neighbours'");
  }
  const Undo undo = restore(raw_);
  // Splits segment i - 1 at the new anchor; its outer handles stay, the new ones lie along the chord.
  const std::size_t count = raw_.points.size();
  const glm::dvec3 h = (raw_.points[(3 * i) % count] - raw_.points[3 * (i - 1)]) / 6.0;
  const glm::dvec3 added[3] = {p - h, p, p + h};
  raw_.points.insert(raw_.points.begin() + static_cast<std::ptrdiff_t>(3 * i - 1), added, added + 3);
  if (!raw_.times.empty()) raw_.times.insert(raw_.times.begin() + static_cast<std::ptrdiff_t>(i), t);
  if (n < kSmallPath) return rebuild_all(what, undo);
  const SegmentChange change{i - 1, 1, 2};
  return commit_changes(&change, 1, what, undo);
}

namespace {

// The Catmull-Rom rule's tangent at new point i of `raw` (per second with times, else per unit of
// the knot parameter); one-sided at an open path's ends.
glm::dvec3 default_tangent(const RawPath& raw, std::size_t i) {
  const std::size_t count = raw.points.size();
  const glm::dvec3 p = raw.points[i];
  const bool first = i == 0 && !raw.closed, last = i + 1 == count && !raw.closed;
  const glm::dvec3 before = raw.points[(i + count - 1) % count], after = raw.points[(i + 1) % count];
  const std::vector<double>& t = raw.times;
  if (t.empty()) return first ? after - p : last ? p - before : 0.5 * (after - before);
  if (i == 0) return (after - p) / (t[1] - t[0]);
  if (last) return (p - before) / (t[i] - t[i - 1]);
  return (after - before) / (t[i + 1] - t[i - 1]);
}

}  // namespace

Status PathEditor::insert_point(std::size_t i, const glm::dvec3& p, double time, const glm::dvec3& tangent) {
  const char* what = "insert point";
  if (Status s = check_point(raw_, what, i, p); !s) return s;
  if (raw_.kind == PathKind::kBezier) return insert_bezier_anchor(i, p, time);
  const std::size_t n = raw_.points.size();
  if (i > n) return bad(ErrorCode::kOutOfRange, what, i, "a new point goes at 0 .. " + std::to_string(n));
  double value = time;
  if (!raw_.times.empty()) {
    const std::vector<double>& t = raw_.times;
    if (std::isnan(value)) {
      if (i == 0) value = t[0] - (t[1] - t[0]);
      else if (i >= t.size()) value = t.back() + (t.back() - t[t.size() - 2]);
      else value = 0.5 * (t[i - 1] + t[i]);
    }
    if (!std::isfinite(value)) return bad(ErrorCode::kNotFinite, what, i, "times must be finite");
    if ((i > 0 && !(value > t[i - 1])) || (i < t.size() && !(value < t[i])))
      return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: the new time goes between its neighbours'");
  }
  const auto at_i = [i](auto& v) { return v.begin() + static_cast<std::ptrdiff_t>(i); };
  raw_.points.insert(at_i(raw_.points), p);
  if (!raw_.times.empty()) raw_.times.insert(at_i(raw_.times), value);
  const bool tangents = !raw_.tangents.empty(), pairs = !raw_.in_tangents.empty();
  if (tangents || pairs) {
    const glm::dvec3 m = finite3(tangent) ? tangent : default_tangent(raw_, i);
    if (tangents) raw_.tangents.insert(at_i(raw_.tangents), m);
    if (pairs) {
      raw_.in_tangents.insert(at_i(raw_.in_tangents), m);
      raw_.out_tangents.insert(at_i(raw_.out_tangents), m);
    }
  }
  const Undo undo = [i](RawPath& raw) {
    const auto erase = [i](auto& v) {
      if (!v.empty()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
    };
    erase(raw.points);
    erase(raw.times);
    erase(raw.tangents);
    erase(raw.in_tangents);
    erase(raw.out_tangents);
  };
  if (Status distinct = check_distinct_neighbours(raw_, what, i); !distinct) {
    undo(raw_);
    return distinct;
  }
  return commit(static_cast<std::ptrdiff_t>(i), +1, what, undo);
}

Status PathEditor::insert_at_distance(double distance) {
  const char* what = "insert at distance";
  if (!std::isfinite(distance)) return Status(ErrorCode::kNotFinite, "", "edit: insert at distance: the distance must be finite");
  if (raw_.kind == PathKind::kStep)
    return Status(ErrorCode::kUnsupported, "", "edit: insert at distance: a step path does not travel; insert a key by index");
  const BakedPath& path = *path_;
  if (!(distance > 0.0 && distance < path.length()))
    return Status(ErrorCode::kOutOfRange, "",
                  "edit: insert at distance: " + std::to_string(distance) + " is not inside the path (0, " +
                      std::to_string(path.length()) + ")");
  const SegmentLocation loc = path.locate_distance_exact(distance);
  const std::size_t seg = loc.segment;
  const double u = loc.u;
  if (!(u > 0.0 && u < 1.0))
    return Status(ErrorCode::kOutOfRange, "", "edit: insert at distance: that is a knot already (segment " + std::to_string(seg) + ")");
  const glm::dvec3 p = path.position(loc);
  if (raw_.kind == PathKind::kBezier) {
    // de Casteljau: the two halves are the same curve.
    BezierSegment left, right;
    split(path.segment(seg), u, &left, &right);
    const Undo undo = restore(raw_);
    raw_.points[3 * seg + 1] = left.p[1];
    raw_.points[3 * seg + 2] = left.p[2];
    const glm::dvec3 added[3] = {left.p[3], right.p[1], right.p[2]};
    raw_.points.insert(raw_.points.begin() + static_cast<std::ptrdiff_t>(3 * seg + 3), added, added + 3);
    if (!raw_.times.empty()) raw_.times.insert(raw_.times.begin() + static_cast<std::ptrdiff_t>(seg + 1), path.time_of(loc));
    if (raw_.segment_count() < kSmallPath + 1) return rebuild_all(what, undo);
    const SegmentChange change{seg, 1, 2};
    return commit_changes(&change, 1, what, undo);
  }
  const double time = raw_.times.empty() ? std::numeric_limits<double>::quiet_NaN() : path.time_of(loc);
  glm::dvec3 point = p;
  glm::dvec3 tangent(std::numeric_limits<double>::quiet_NaN());
  if (raw_.kind == PathKind::kHermite && (!raw_.tangents.empty() || !raw_.in_tangents.empty())) {
    const glm::dvec3 d = path.derivatives(loc).d1;  // per unit of u
    // With times, tangents are per second and the split keeps the curve exactly; without, each half
    // is one unit of parameter, which one tangent per point can only average (0.5 p'(u)).
    tangent = raw_.times.empty() ? 0.5 * d : d / (raw_.times[seg + 1] - raw_.times[seg]);
  } else if (raw_.kind == PathKind::kBSpline) {
    // The control point whose knot point, (c_i + 4 c + c_i+1) / 6, is the curve's point here.
    const std::size_t count = raw_.points.size();
    point = (6.0 * p - raw_.points[seg] - raw_.points[(seg + 1) % count]) / 4.0;
  }
  return insert_point(seg + 1, point, time, tangent);
}

}  // namespace pathrail
