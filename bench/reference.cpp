#include "reference.hpp"

#include <algorithm>
#include <cmath>

namespace pathrail_bench {

namespace {

double speed(const pathrail::BezierSegment& s, double u) {
  const double v = 1.0 - u;
  const glm::dvec3 d = 3.0 * (v * v * (s.p[1] - s.p[0]) + 2.0 * v * u * (s.p[2] - s.p[1]) + u * u * (s.p[3] - s.p[2]));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

constexpr double kXgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kWgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

double gk(const pathrail::BezierSegment& s, double a, double b, double tolerance, int depth) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double kronrod = kWgk[7] * speed(s, c);
  double gauss = kWg[3] * speed(s, c);
  for (int j = 0; j < 7; ++j) {
    const double f = speed(s, c - h * kXgk[j]) + speed(s, c + h * kXgk[j]);
    kronrod += kWgk[j] * f;
    if (j % 2 == 1) gauss += kWg[j / 2] * f;
  }
  kronrod *= h;
  gauss *= h;
  if (std::fabs(kronrod - gauss) <= tolerance || depth > 50) return kronrod;
  return gk(s, a, c, 0.5 * tolerance, depth + 1) + gk(s, c, b, 0.5 * tolerance, depth + 1);
}

}  // namespace

double gk_length(const pathrail::BezierSegment& s, double a, double b, double tolerance) {
  if (!(b > a)) return 0.0;
  return gk(s, a, b, tolerance, 0);
}

ReferenceLengths reference_lengths(const std::vector<pathrail::BezierSegment>& segments) {
  ReferenceLengths r;
  r.segment.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const glm::dvec3 chord = segments[i].p[3] - segments[i].p[0];
    const double scale = std::max(std::sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z),
                                  gk_length(segments[i], 0.0, 1.0, INFINITY));
    r.segment[i] = gk_length(segments[i], 0.0, 1.0, 1e-13 * scale + 1e-300);
    r.total += r.segment[i];
  }
  return r;
}

namespace {

// Signed arc length from a to b along the path (a before b gives a positive value).
double between(const std::vector<pathrail::BezierSegment>& segments, const ReferenceLengths& ref,
               pathrail::SegmentLocation a, pathrail::SegmentLocation b, double tolerance) {
  const bool forward = a.segment < b.segment || (a.segment == b.segment && a.u <= b.u);
  if (!forward) return -between(segments, ref, b, a, tolerance);
  if (a.segment == b.segment) return gk_length(segments[a.segment], a.u, b.u, tolerance);
  double sum = gk_length(segments[a.segment], a.u, 1.0, tolerance);
  for (std::size_t s = a.segment + 1; s < b.segment; ++s) sum += ref.segment[s];
  return sum + gk_length(segments[b.segment], 0.0, b.u, tolerance);
}

}  // namespace

SpacingError spacing_error(const std::vector<pathrail::BezierSegment>& segments, const ReferenceLengths& reference,
                           const std::vector<pathrail::SegmentLocation>& locations) {
  SpacingError e;
  if (locations.size() < 2) return e;
  const std::size_t m = locations.size() - 1;
  const double step = reference.total / static_cast<double>(m);
  std::vector<double> errors(m);
  double sum2 = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double ds = between(segments, reference, locations[k], locations[k + 1], 1e-13 * step);
    if (ds < 0.0) ++e.backwards;
    errors[k] = std::fabs(ds / step - 1.0);
    sum2 += errors[k] * errors[k];
  }
  e.rms = std::sqrt(sum2 / static_cast<double>(m));
  std::vector<double> sorted = errors;
  const std::size_t at = std::min(m - 1, static_cast<std::size_t>(0.999 * static_cast<double>(m)));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(at), sorted.end());
  e.p999 = sorted[at];
  e.max = *std::max_element(errors.begin(), errors.end());
  return e;
}

}  // namespace pathrail_bench
