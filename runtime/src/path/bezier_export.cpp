#include "pathrail/path/bezier_export.hpp"

namespace pathrail {

RawPath to_bezier_path(const BakedPath& path) {
  RawPath raw;
  raw.name = path.name();
  raw.closed = path.closed();
  raw.dimensions = path.dimensions();
  if (path.has_times()) raw.times = path.knots();
  const SegmentView segments = path.segments();
  if (path.kind() == PathKind::kStep) {
    raw.kind = PathKind::kStep;
    for (const BezierSegment& s : segments) raw.points.push_back(s.p[0]);
    if (!path.closed()) raw.points.push_back(path.end_point());
    return raw;
  }
  raw.kind = PathKind::kBezier;
  for (const BezierSegment& s : segments) {
    raw.points.push_back(s.p[0]);
    raw.points.push_back(s.p[1]);
    raw.points.push_back(s.p[2]);
  }
  if (!path.closed()) raw.points.push_back(segments.back().p[3]);
  return raw;
}

}  // namespace pathrail
