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

Status PathEditor::commit_changes(RawPath edited, const SegmentChange* changes, std::size_t count) {
  std::shared_ptr<const BakedPath> path = path_;
  std::size_t rebaked = 0;
  for (std::size_t c = 0; c < count; ++c) {
    Result<BakedPath> next = rebuild_path(*path, edited, changes[c], options_);
    if (!next) return next.status();
    path = std::make_shared<const BakedPath>(std::move(next).value());
    rebaked += changes[c].inserted;
  }
  // Frames for the final path, window by window (each call re-transports its window only).
  auto frames = std::make_shared<RotationMinimizingFrames>(
      RotationMinimizingFrames::edited(*frames_, *path, changes[0].first, changes[0].removed, changes[0].inserted));
  for (std::size_t c = 1; c < count; ++c)
    *frames = RotationMinimizingFrames::edited(*frames, *path, changes[c].first, changes[c].removed, changes[c].inserted);
  raw_ = std::move(edited);
  path_ = std::move(path);
  frames_ = std::move(frames);
  last_rebaked_ = rebaked;
  return Status();
}

Status PathEditor::rebuild_all(RawPath edited, const char* what) {
  Result<BakedPath> baked = build_path(edited, options_);
  if (!baked)
    return Status(baked.status().code(), baked.status().location(), std::string("edit: ") + what + ": " + baked.status().message());
  path_ = std::make_shared<const BakedPath>(std::move(baked).value());
  frames_ = make_frame_table(*path_);
  last_rebaked_ = edited.segment_count();
  raw_ = std::move(edited);
  return Status();
}

Status PathEditor::commit(RawPath edited, std::ptrdiff_t index, int delta, const char* what) {
  const std::size_t n_old = raw_.segment_count(), n_new = edited.segment_count();
  if (n_old < kSmallPath || n_new < kSmallPath) return rebuild_all(std::move(edited), what);
  // The segments that read the point (in the numbering where it exists: new for an insert, old
  // for a remove): i - 2 .. i + 1 or i - 1 .. i.
  const std::ptrdiff_t lo_a = index - (reads_neighbours(raw_) ? 2 : 1), hi_a = index + (reads_neighbours(raw_) ? 2 : 1);
  const std::ptrdiff_t n_ref = static_cast<std::ptrdiff_t>(delta < 0 ? n_old : n_new);
  const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(lo_a, 0), hi = std::min(hi_a, n_ref);
  const std::size_t len = static_cast<std::size_t>(hi - lo);
  SegmentChange changes[2];
  std::size_t count = 1;
  changes[0].first = static_cast<std::size_t>(lo);
  changes[0].removed = delta > 0 ? len - 1 : len;
  changes[0].inserted = delta < 0 ? len - 1 : len;
  if (edited.closed) {
    // The part of the window past the seam, in the final numbering (count-neutral).
    const std::ptrdiff_t n_final = static_cast<std::ptrdiff_t>(n_new);
    if (lo_a < 0) changes[count++] = {static_cast<std::size_t>(n_final + lo_a), static_cast<std::size_t>(-lo_a),
                                      static_cast<std::size_t>(-lo_a)};
    if (hi_a > n_ref) changes[count++] = {0, static_cast<std::size_t>(hi_a - n_ref), static_cast<std::size_t>(hi_a - n_ref)};
  }
  Status s = commit_changes(std::move(edited), changes, std::min<std::size_t>(count, 2));
  if (!s) return Status(s.code(), s.location(), std::string("edit: ") + what + ": " + s.message());
  return s;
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

}  // namespace

Status PathEditor::move_point(std::size_t i, const glm::dvec3& p) {
  const char* what = "move point";
  const std::size_t n = raw_.points.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " points");
  if (Status s = check_point(raw_, what, i, p); !s) return s;
  RawPath edited = raw_;
  edited.points[i] = p;
  if (i > 0 || edited.closed)
    if (Status s = check_distinct(edited, what, i, i + n - 1, i); !s) return s;
  if (i + 1 < n || edited.closed)
    if (Status s = check_distinct(edited, what, i, i, i + 1); !s) return s;
  if (raw_.kind == PathKind::kBezier) {
    // Control point i belongs to segment i / 3, and an anchor (i % 3 == 0) to the one before too.
    const std::size_t segments = raw_.segment_count();
    const std::size_t s = std::min(i / 3, segments - 1);
    const std::size_t first = i % 3 == 0 && i > 0 ? i / 3 - 1 : s;
    const std::size_t last = i % 3 == 0 ? std::min(i / 3, segments - 1) : s;
    if (segments < kSmallPath || (raw_.closed && i == 0)) return rebuild_all(std::move(edited), what);
    const SegmentChange change{first, last - first + 1, last - first + 1};
    Status st = commit_changes(std::move(edited), &change, 1);
    return st ? st : Status(st.code(), st.location(), at(what, i) + ": " + st.message());
  }
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), 0, what);
}

Status PathEditor::set_tangent(std::size_t i, const glm::dvec3& tangent) {
  const char* what = "set tangent";
  if (raw_.kind != PathKind::kHermite || raw_.tangents.empty())
    return bad(ErrorCode::kUnsupported, what, i, "the path has no `tangents` (a hermite path with one tangent per point)");
  if (i >= raw_.tangents.size()) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(raw_.tangents.size()) + " tangents");
  if (!finite3(tangent)) return bad(ErrorCode::kNotFinite, what, i, "tangents must be finite");
  RawPath edited = raw_;
  edited.tangents[i] = tangent;
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), 0, what);
}

Status PathEditor::set_in_tangent(std::size_t i, const glm::dvec3& tangent) {
  const char* what = "set in tangent";
  if (raw_.kind != PathKind::kHermite || raw_.in_tangents.empty())
    return bad(ErrorCode::kUnsupported, what, i, "the path has no `in_tangents`");
  if (i >= raw_.in_tangents.size()) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(raw_.in_tangents.size()) + " in tangents");
  if (!finite3(tangent)) return bad(ErrorCode::kNotFinite, what, i, "tangents must be finite");
  RawPath edited = raw_;
  edited.in_tangents[i] = tangent;
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), 0, what);
}

Status PathEditor::set_out_tangent(std::size_t i, const glm::dvec3& tangent) {
  const char* what = "set out tangent";
  if (raw_.kind != PathKind::kHermite || raw_.out_tangents.empty())
    return bad(ErrorCode::kUnsupported, what, i, "the path has no `out_tangents`");
  if (i >= raw_.out_tangents.size()) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(raw_.out_tangents.size()) + " out tangents");
  if (!finite3(tangent)) return bad(ErrorCode::kNotFinite, what, i, "tangents must be finite");
  RawPath edited = raw_;
  edited.out_tangents[i] = tangent;
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), 0, what);
}

Status PathEditor::set_time(std::size_t i, double time) {
  const char* what = "set time";
  if (raw_.times.empty()) return bad(ErrorCode::kUnsupported, what, i, "the path has no times");
  const std::size_t n = raw_.times.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " times");
  if (!std::isfinite(time)) return bad(ErrorCode::kNotFinite, what, i, "times must be finite");
  if ((i > 0 && !(time > raw_.times[i - 1])) || (i + 1 < n && !(time < raw_.times[i + 1])))
    return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: keep it between its neighbours");
  RawPath edited = raw_;
  edited.times[i] = time;
  // A step or linear path's segments do not read times, but the time steps are checked per segment.
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(std::min(i, raw_.segment_count())), 0, what);
}

Status PathEditor::remove_point(std::size_t i) {
  const char* what = "remove point";
  if (raw_.kind == PathKind::kBezier) {
    // Anchor i and its two handles; the neighbouring segments merge (keeping their outer handles).
    const std::size_t knots = raw_.closed ? raw_.segment_count() : raw_.segment_count() + 1;
    if (i >= knots) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(knots) + " anchors");
    if (raw_.points.size() < raw_.minimum_points() + 3)
      return bad(ErrorCode::kTooFewPoints, what, i, "a bezier path keeps at least one segment");
    RawPath edited = raw_;
    const std::size_t n = raw_.segment_count();
    std::size_t from = i == 0 ? 0 : 3 * i - 1;
    if (!raw_.closed && i + 1 == knots) from = 3 * i - 2;
    if (raw_.closed && i == 0) {
      // The loop now starts at anchor 1: drop anchor 0's handles and itself, then move anchor 1's
      // in-handle (now the first point) to the end, where the loop closes.
      edited.points.erase(edited.points.begin(), edited.points.begin() + 2);
      edited.points.pop_back();
      std::rotate(edited.points.begin(), edited.points.begin() + 1, edited.points.end());
      if (!edited.times.empty()) {
        const std::vector<double>& t = raw_.times;
        edited.times.assign(t.begin() + 1, t.end() - 1);
        edited.times.push_back(t.back() + (t[1] - t[0]));
      }
      return rebuild_all(std::move(edited), what);  // the loop's start moved: a full rebuild
    }
    edited.points.erase(edited.points.begin() + static_cast<std::ptrdiff_t>(from),
                        edited.points.begin() + static_cast<std::ptrdiff_t>(from + 3));
    if (!edited.times.empty()) edited.times.erase(edited.times.begin() + static_cast<std::ptrdiff_t>(i));
    SegmentChange change{i == 0 ? 0 : i - 1, i == 0 || (!raw_.closed && i + 1 == knots) ? 1u : 2u, 0};
    if (i + 1 == knots && !raw_.closed) change.first = n - 1;
    change.inserted = change.removed - 1;
    if (n < kSmallPath) return rebuild_all(std::move(edited), what);
    Status st = commit_changes(std::move(edited), &change, 1);
    return st ? st : Status(st.code(), st.location(), at(what, i) + ": " + st.message());
  }
  const std::size_t n = raw_.points.size();
  if (i >= n) return bad(ErrorCode::kOutOfRange, what, i, "the path has " + std::to_string(n) + " points");
  if (n <= raw_.minimum_points())
    return bad(ErrorCode::kTooFewPoints, what, i,
               std::string("a ") + path_kind_name(raw_.kind) + " path needs at least " +
                   std::to_string(raw_.minimum_points()) + " points");
  RawPath edited = raw_;
  edited.points.erase(edited.points.begin() + static_cast<std::ptrdiff_t>(i));
  const auto erase_at = [i](std::vector<glm::dvec3>& v) {
    if (!v.empty()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  };
  erase_at(edited.tangents);
  erase_at(edited.in_tangents);
  erase_at(edited.out_tangents);
  if (!edited.times.empty()) edited.times.erase(edited.times.begin() + static_cast<std::ptrdiff_t>(i));
  if (i > 0 && (i < edited.points.size() || edited.closed))
    if (Status s = check_distinct(edited, what, i, i - 1 + edited.points.size(), i); !s) return s;
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), -1, what);
}

Status PathEditor::insert_point(std::size_t i, const glm::dvec3& p, double time, const glm::dvec3& tangent) {
  const char* what = "insert point";
  if (Status s = check_point(raw_, what, i, p); !s) return s;
  RawPath edited = raw_;
  if (raw_.kind == PathKind::kBezier) {
    const std::size_t n = raw_.segment_count();
    const std::size_t knots = raw_.closed ? n : n + 1;
    if (i == 0 || i >= (raw_.closed ? knots + 1 : knots))
      return bad(ErrorCode::kOutOfRange, what, i, "a new anchor goes between two anchors: 1 .. " + std::to_string(raw_.closed ? knots : knots - 1));
    // Splits segment i - 1 at the new anchor; its outer handles stay, the new ones lie along the chord.
    const std::size_t count = raw_.points.size();
    const glm::dvec3 a = raw_.points[3 * (i - 1)], b = raw_.points[(3 * i) % count];
    const glm::dvec3 h = (b - a) / 6.0;
    const std::vector<glm::dvec3> added = {p - h, p, p + h};
    edited.points.insert(edited.points.begin() + static_cast<std::ptrdiff_t>(3 * i - 1), added.begin(), added.end());
    if (!edited.times.empty()) {
      const double t = std::isnan(time) ? 0.5 * (raw_.times[i - 1] + raw_.times[i]) : time;
      if (!(t > raw_.times[i - 1] && t < raw_.times[i]))
        return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: the new time goes between its neighbours'");
      edited.times.insert(edited.times.begin() + static_cast<std::ptrdiff_t>(i), t);
    }
    const SegmentChange change{i - 1, 1, 2};
    if (n < kSmallPath) return rebuild_all(std::move(edited), what);
    Status st = commit_changes(std::move(edited), &change, 1);
    return st ? st : Status(st.code(), st.location(), at(what, i) + ": " + st.message());
  }
  const std::size_t n = raw_.points.size();
  if (i > n) return bad(ErrorCode::kOutOfRange, what, i, "a new point goes at 0 .. " + std::to_string(n));
  edited.points.insert(edited.points.begin() + static_cast<std::ptrdiff_t>(i), p);
  if (!raw_.times.empty()) {
    const std::vector<double>& t = raw_.times;
    double value = time;
    if (std::isnan(value)) {
      if (i == 0) value = t[0] - (t[1] - t[0]);
      else if (i >= t.size()) value = t.back() + (t.back() - t[t.size() - 2]);
      else value = 0.5 * (t[i - 1] + t[i]);
    }
    if (!std::isfinite(value)) return bad(ErrorCode::kNotFinite, what, i, "times must be finite");
    if ((i > 0 && !(value > t[i - 1])) || (i < t.size() && !(value < t[i])))
      return bad(ErrorCode::kNotIncreasing, what, i, "times must strictly increase: the new time goes between its neighbours'");
    edited.times.insert(edited.times.begin() + static_cast<std::ptrdiff_t>(i), value);
  }
  const bool has_tangents = !raw_.tangents.empty() || !raw_.in_tangents.empty();
  if (has_tangents) {
    glm::dvec3 m = tangent;
    if (!finite3(m)) {
      // The Catmull-Rom rule's tangent at the new point (per second with times, else per unit of
      // the knot parameter); one-sided at an open path's ends.
      const std::size_t count = edited.points.size();
      const bool first = i == 0 && !edited.closed, last = i + 1 == count && !edited.closed;
      const glm::dvec3 before = edited.points[(i + count - 1) % count], after = edited.points[(i + 1) % count];
      const std::vector<double>& t = edited.times;
      if (t.empty()) {
        m = first ? after - p : last ? p - before : 0.5 * (after - before);
      } else if (first || i == 0) {
        m = (after - p) / (t[1] - t[0]);
      } else if (last) {
        m = (p - before) / (t[i] - t[i - 1]);
      } else {
        m = (after - before) / (t[i + 1] - t[i - 1]);
      }
    }
    const auto insert_at = [i, &m](std::vector<glm::dvec3>& v) {
      if (!v.empty()) v.insert(v.begin() + static_cast<std::ptrdiff_t>(i), m);
    };
    insert_at(edited.tangents);
    insert_at(edited.in_tangents);
    insert_at(edited.out_tangents);
  }
  {
    const std::size_t count = edited.points.size();
    if (i > 0 || edited.closed)
      if (Status s = check_distinct(edited, what, i, i + count - 1, i); !s) return s;
    if (i + 1 < count || edited.closed)
      if (Status s = check_distinct(edited, what, i, i, i + 1); !s) return s;
  }
  return commit(std::move(edited), static_cast<std::ptrdiff_t>(i), +1, what);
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
    RawPath edited = raw_;
    const std::size_t count = raw_.points.size();
    edited.points[3 * seg + 1] = left.p[1];
    edited.points[3 * seg + 2] = left.p[2];
    const std::vector<glm::dvec3> added = {left.p[3], right.p[1], right.p[2]};
    (void)count;
    edited.points.insert(edited.points.begin() + static_cast<std::ptrdiff_t>(3 * seg + 3), added.begin(), added.end());
    if (!edited.times.empty())
      edited.times.insert(edited.times.begin() + static_cast<std::ptrdiff_t>(seg + 1), path.time_of(loc));
    const SegmentChange change{seg, 1, 2};
    if (raw_.segment_count() < kSmallPath) return rebuild_all(std::move(edited), what);
    return commit_changes(std::move(edited), &change, 1);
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
