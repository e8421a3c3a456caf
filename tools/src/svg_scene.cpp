#include "svg_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include <glm/geometric.hpp>

namespace pathrail::svg_detail {

const KnotClass kKnotClasses[kKnotClassCount] = {
    {"c2", "#2ca02c", "C2 join"},
    {"c1", "#1f77b4", "C1 join"},
    {"g1", "#ff7f0e", "G1 only (tangent direction kept, speed jumps)"},
    {"corner", "#d62728", "corner (C0/G0)"},
    {"end", "#000000", "open end"},
};

int knot_class(const JoinContinuity& j) {
  if (j.c >= 2) return 0;
  if (j.c == 1) return 1;
  if (j.g >= 1) return 2;
  return 3;
}

double curvature(const BezierSegment& s, double u) {
  const SegmentDerivatives d = evaluate_derivatives(s, u);
  const double speed = glm::length(d.d1);
  if (!(speed > 0.0)) return 0.0;
  const double k = glm::length(glm::cross(d.d1, d.d2)) / (speed * speed * speed);
  return std::isfinite(k) ? k : 0.0;
}

bool drawn_as_curve(const BakedPath& path) { return path.kind() != PathKind::kStep && path.segment_count() > 0; }

namespace {

std::vector<RailSample> sample_frames(const RailSet& set, std::size_t index, double start, double duration, int n) {
  std::vector<RailSample> frames;
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 ? start : start + duration * k / (n - 1);
    frames.push_back(set.sample(index, t));
  }
  return frames;
}

// Positions at the ends of m pieces, and |velocity| at each piece's middle (widening `samples`'
// speed range).
void sample_speed(const RailSet& set, std::size_t index, double start, double duration, int m, RailInfo* info,
                  RailSamples* samples) {
  for (int k = 0; k <= m; ++k)
    info->speed_points.push_back(set.sample(index, start + duration * k / m).transform.position);
  for (int k = 0; k < m; ++k) {
    const double v = glm::length(set.sample(index, start + duration * (k + 0.5) / m, nullptr, SampleFields::kVelocity).velocity);
    const double speed = std::isfinite(v) ? v : 0.0;
    info->speeds.push_back(speed);
    samples->min_speed = std::min(samples->min_speed, speed);
    samples->max_speed = std::max(samples->max_speed, speed);
  }
}

}  // namespace

RailSamples sample_rails(const std::vector<SvgRail>& rails, const SvgOptions& options) {
  RailSamples samples;
  samples.rails.resize(rails.size());
  for (std::size_t r = 0; r < rails.size(); ++r) {
    const RailSet& set = *rails[r].set;
    const std::size_t index = rails[r].index;
    const BakedRail& rail = set.rails()[index];
    RailInfo& ri = samples.rails[r];
    ri.name = rail.name();
    const double start = rail.start_time(), duration = rail.duration();
    if (options.layers.frames) {
      const int n = options.frames_per_rail > 0 ? options.frames_per_rail : svg_auto_frame_count(duration);
      ri.frames = sample_frames(set, index, start, duration, n);
    }
    if (options.layers.speed) sample_speed(set, index, start, duration, options.speed_pieces, &ri, &samples);
  }
  for (const RailInfo& ri : samples.rails) {
    samples.any_frames = samples.any_frames || !ri.frames.empty();
    samples.any_speed = samples.any_speed || !ri.speeds.empty();
  }
  return samples;
}

Bounds picture_bounds(const std::vector<SvgPath>& paths, const SvgOptions& options, const RailSamples& rails) {
  const SvgPlane plane = options.plane;
  Bounds box;
  for (const SvgPath& sp : paths) {
    const BakedPath& path = *sp.path;
    box.add(project(path.start_point(), plane));
    box.add(project(path.end_point(), plane));
    for (const BezierSegment& s : path.segments())
      for (const glm::dvec3& p : s.p) box.add(project(p, plane));
    if (options.layers.control_polygon)
      for (const glm::dvec3& p : sp.control_polygon) box.add(project(p, plane));
  }
  for (const RailInfo& ri : rails.rails) {
    for (const RailSample& f : ri.frames) box.add(project(f.transform.position, plane));
    for (const glm::dvec3& p : ri.speed_points) box.add(project(p, plane));
  }
  return box;
}

namespace {

// The colour scale tops out at the 95th percentile, so one sharp bend does not darken the rest.
double curvature_scale(std::vector<double> curvatures) {
  if (curvatures.empty()) return 0.0;
  std::sort(curvatures.begin(), curvatures.end());
  const double top = curvatures[(curvatures.size() - 1) * 95 / 100];
  return top > 0.0 ? top : curvatures.back();
}

}  // namespace

PathAnalysis analyze_paths(const std::vector<SvgPath>& paths, const SvgOptions& options, double tolerance) {
  const SvgLayers& layers = options.layers;
  PathAnalysis analysis;
  analysis.paths.resize(paths.size());
  std::vector<double> curvatures;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const BakedPath& path = *paths[i].path;
    if (!drawn_as_curve(path)) continue;
    PathInfo& info = analysis.paths[i];
    if (layers.knots) info.joins = analyze_continuity(path);
    if (layers.flattened) {
      FlattenOptions fo;
      fo.tolerance = tolerance;
      Result<Polyline> line = flatten_path(path, fo);
      if (line) {
        info.has_polyline = true;
        info.polyline = std::move(line).value();
      }
    }
    if (layers.curvature)
      for (const BezierSegment& s : path.segments())
        for (int k = 0; k < options.curvature_pieces; ++k)
          curvatures.push_back(curvature(s, (k + 0.5) / options.curvature_pieces));
  }
  analysis.max_curvature = curvature_scale(std::move(curvatures));
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const JoinContinuity& j : analysis.paths[i].joins) analysis.has_class[knot_class(j)] = true;
    const BakedPath& path = *paths[i].path;
    if (layers.knots && !path.closed() && drawn_as_curve(path)) analysis.has_class[kOpenEndClass] = true;
  }
  return analysis;
}

}  // namespace pathrail::svg_detail
