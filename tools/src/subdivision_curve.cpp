#include "pathrail/tools/subdivision_curve.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace pathrail {

namespace {
std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

SmoothingWeights symmetric_weights(double alpha) noexcept {
  return {(1.0 - alpha) / 2.0, alpha, (1.0 - alpha) / 2.0};
}

const char* subdivision_scheme_name(SubdivisionScheme scheme) noexcept {
  switch (scheme) {
    case SubdivisionScheme::kBSpline: return "bspline";
    case SubdivisionScheme::kChaikin: return "chaikin";
    case SubdivisionScheme::kCustom: return "custom";
  }
  return "bspline";
}

bool parse_subdivision_scheme(const char* name, SubdivisionScheme* out) noexcept {
  for (SubdivisionScheme s : {SubdivisionScheme::kBSpline, SubdivisionScheme::kChaikin, SubdivisionScheme::kCustom})
    if (std::strcmp(name, subdivision_scheme_name(s)) == 0) {
      *out = s;
      return true;
    }
  return false;
}

Status validate_weights(const SmoothingWeights& w) {
  if (!std::isfinite(w.a) || !std::isfinite(w.b) || !std::isfinite(w.c))
    return Status(ErrorCode::kNotFinite, "weights", "smoothing weights must be finite");
  const double sum = w.a + w.b + w.c;
  if (!(std::fabs(sum - 1.0) <= kWeightSumTolerance))
    return Status(ErrorCode::kOutOfRange, "weights",
                  "smoothing weights must sum to 1 within 1e-12, got " + number_text(w.a) + " + " + number_text(w.b) +
                      " + " + number_text(w.c) + " = " + number_text(sum));
  return Status();
}

std::vector<glm::dvec3> insert_midpoints(const std::vector<glm::dvec3>& v, bool closed) {
  const std::size_t n = v.size();
  if (n < 2) return v;
  std::vector<glm::dvec3> out;
  out.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(v[i]);
    if (i + 1 < n) out.push_back(0.5 * (v[i] + v[i + 1]));
    else if (closed) out.push_back(0.5 * (v[i] + v[0]));
  }
  return out;
}

std::vector<glm::dvec3> smooth(const std::vector<glm::dvec3>& v, bool closed, const SmoothingWeights& w) {
  const std::size_t n = v.size();
  if (n < 2) return v;
  std::vector<glm::dvec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 prev, next;
    if (closed) {
      prev = v[(i + n - 1) % n];
      next = v[(i + 1) % n];
    } else {
      prev = i > 0 ? v[i - 1] : 2.0 * v[0] - v[1];
      next = i + 1 < n ? v[i + 1] : 2.0 * v[n - 1] - v[n - 2];
    }
    out[i] = w.a * prev + w.b * v[i] + w.c * next;
  }
  // Symmetric weights with reflected phantoms keep open ends fixed in exact arithmetic: make it exact.
  if (!closed && w.a == w.c) {
    out[0] = v[0];
    out[n - 1] = v[n - 1];
  }
  return out;
}

std::vector<glm::dvec3> chaikin_step(const std::vector<glm::dvec3>& v, bool closed) {
  const std::size_t n = v.size();
  if (n < 2) return v;
  std::vector<glm::dvec3> out;
  out.reserve(2 * n);
  if (!closed) out.push_back(v[0]);
  const std::size_t edges = closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % n];
    out.push_back(0.75 * a + 0.25 * b);
    out.push_back(0.25 * a + 0.75 * b);
  }
  if (!closed) out.push_back(v[n - 1]);
  return out;
}

std::size_t subdivided_point_count(std::size_t n, bool closed, SubdivisionScheme scheme, int levels) noexcept {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  for (int level = 0; level < levels && n >= 2; ++level) {
    if (n > kMax / 2) return kMax;
    if (closed) n = 2 * n;
    else n = scheme == SubdivisionScheme::kChaikin ? 2 * n : 2 * n - 1;
  }
  return n;
}

Result<std::vector<glm::dvec3>> subdivide(const std::vector<glm::dvec3>& polygon, bool closed,
                                          const SubdivisionOptions& options) {
  if (options.scheme == SubdivisionScheme::kCustom) {
    Status st = validate_weights(options.weights);
    if (!st) return st;
  }
  if (options.levels < 0) return Status(ErrorCode::kOutOfRange, "levels", "the number of levels must be >= 0");
  const std::size_t need = closed ? 3 : 2;
  if (polygon.size() < need)
    return Status(ErrorCode::kTooFewPoints, "points",
                  std::string(closed ? "a closed" : "an open") + " control polygon needs at least " +
                      std::to_string(need) + " points, got " + std::to_string(polygon.size()));
  for (std::size_t i = 0; i < polygon.size(); ++i)
    if (!std::isfinite(polygon[i].x) || !std::isfinite(polygon[i].y) || !std::isfinite(polygon[i].z))
      return Status(ErrorCode::kNotFinite, "points/" + std::to_string(i), "control points must be finite");
  const std::size_t count = subdivided_point_count(polygon.size(), closed, options.scheme, options.levels);
  if (count > options.max_points)
    return Status(ErrorCode::kLimitExceeded, "levels",
                  std::to_string(options.levels) + " levels would make more than " + std::to_string(options.max_points) +
                      " points");
  const SmoothingWeights weights = options.scheme == SubdivisionScheme::kBSpline ? SmoothingWeights{} : options.weights;
  std::vector<glm::dvec3> v = polygon;
  for (int level = 0; level < options.levels; ++level) {
    if (options.scheme == SubdivisionScheme::kChaikin) v = chaikin_step(v, closed);
    else v = smooth(insert_midpoints(v, closed), closed, weights);
  }
  return v;
}

std::vector<glm::dvec3> limit_positions(const std::vector<glm::dvec3>& v, bool closed, SubdivisionScheme scheme) {
  const std::size_t n = v.size();
  if (n < 2 || scheme == SubdivisionScheme::kCustom) return v;
  const double side = scheme == SubdivisionScheme::kBSpline ? 1.0 / 6.0 : 1.0 / 8.0;
  const double centre = scheme == SubdivisionScheme::kBSpline ? 4.0 / 6.0 : 6.0 / 8.0;
  std::vector<glm::dvec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) {
      out[i] = v[i];
      continue;
    }
    const glm::dvec3& prev = v[(i + n - 1) % n];
    const glm::dvec3& next = v[(i + 1) % n];
    out[i] = side * prev + centre * v[i] + side * next;
  }
  return out;
}

}  // namespace pathrail
