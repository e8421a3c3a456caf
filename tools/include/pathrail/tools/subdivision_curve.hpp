// Modeling by subdivision: a control polygon (open or closed, 2D or 3D) refined level by level by
// linear subdivision (a midpoint on every edge) then linear smoothing (each vertex replaced by
// a v[i-1] + b v[i] + c v[i+1], weights summing to one). The limit curve depends on the weights:
// (1/4, 1/2, 1/4) gives the uniform cubic B-spline of the original polygon (the runtime's `bspline`
// kind); Chaikin's corner cutting gives the uniform quadratic B-spline.
//
// Open polygons: smoothing sees a phantom neighbour reflected through each end vertex
// (v[-1] = 2 v[0] - v[1]), the same rule as the runtime's open `bspline` kind. With symmetric weights
// (a == c) that keeps the end points fixed, and the B-spline scheme converges to exactly the runtime
// open bspline of the original points. Open Chaikin keeps its end points (the quadratic B-spline of
// the polygon with doubled end points: straight from v0 to the first edge's midpoint).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/core/status.hpp"

namespace pathrail {

/// Smoothing weights: v'[i] = a v[i-1] + b v[i] + c v[i+1]. Must be finite and sum to one within
/// kWeightSumTolerance (an affine combination, so the curve does not shrink or drift).
struct SmoothingWeights {
  double a = 0.25;
  double b = 0.5;
  double c = 0.25;
};

/// How far a + b + c may be from 1.
inline constexpr double kWeightSumTolerance = 1e-12;

/// The symmetric family ((1 - alpha)/2, alpha, (1 - alpha)/2) of the notes.
SmoothingWeights symmetric_weights(double alpha) noexcept;

enum class SubdivisionScheme {
  kBSpline,  ///< Midpoints, then (1/4, 1/2, 1/4): uniform cubic B-spline.
  kChaikin,  ///< Corner cutting (1/4 and 3/4 of every edge): uniform quadratic B-spline.
  kCustom,   ///< Midpoints, then the given weights.
};

/// "bspline", "chaikin", "custom".
const char* subdivision_scheme_name(SubdivisionScheme scheme) noexcept;
/// Parses a scheme name; false (and *out unchanged) when unknown.
bool parse_subdivision_scheme(const char* name, SubdivisionScheme* out) noexcept;

struct SubdivisionOptions {
  SubdivisionScheme scheme = SubdivisionScheme::kBSpline;
  SmoothingWeights weights;  ///< Used by kCustom only.
  int levels = 3;            ///< Refinements, >= 0; each roughly doubles the vertex count.
  /// Result size limit: exceeding it is kLimitExceeded (checked before any work). Default 2^24.
  std::size_t max_points = std::size_t{1} << 24;
};

/// Checks weights: finite (kNotFinite at "weights") and |a + b + c - 1| <= 1e-12 (kOutOfRange at
/// "weights", the message giving the sum).
Status validate_weights(const SmoothingWeights& weights);

/// Linear subdivision: a midpoint inserted in every edge (the closing edge too when closed).
/// n points give 2n (closed) or 2n - 1 (open). Fewer than 2 points are returned unchanged.
std::vector<glm::dvec3> insert_midpoints(const std::vector<glm::dvec3>& polygon, bool closed);

/// Linear smoothing with the given weights (not validated here; see validate_weights). Open ends
/// use reflected phantoms (v[-1] = 2 v[0] - v[1]). Fewer than 2 points are returned unchanged.
std::vector<glm::dvec3> smooth(const std::vector<glm::dvec3>& polygon, bool closed, const SmoothingWeights& weights);

/// One level of Chaikin corner cutting: every edge gives its points at 1/4 and 3/4; an open polygon
/// keeps its two end points. n points give 2n (closed) or 2n (open, n >= 2).
std::vector<glm::dvec3> chaikin_step(const std::vector<glm::dvec3>& polygon, bool closed);

/// Number of points after `levels` levels of `scheme` from n points (saturates at SIZE_MAX).
std::size_t subdivided_point_count(std::size_t n, bool closed, SubdivisionScheme scheme, int levels) noexcept;

/// Refines `polygon` by options.levels levels of the scheme. Errors: weights (kCustom) as
/// validate_weights; levels < 0 (kOutOfRange at "levels"); a closed polygon needs 3 points and an
/// open one 2 (kTooFewPoints at "points"); a result larger than max_points (kLimitExceeded at
/// "levels"); non-finite points (kNotFinite at "points/I").
Result<std::vector<glm::dvec3>> subdivide(const std::vector<glm::dvec3>& polygon, bool closed,
                                          const SubdivisionOptions& options);

/// Where each vertex of a polygon ends up on the limit curve of `scheme` (exact for kBSpline and
/// kChaikin; kCustom has no closed form and returns the polygon unchanged):
///  - kBSpline: (v[i-1] + 4 v[i] + v[i+1]) / 6, the cubic B-spline at vertex i's knot (open ends stay);
///  - kChaikin: (v[i-1] + 6 v[i] + v[i+1]) / 8, the quadratic B-spline at vertex i's parameter
///    (open ends stay).
/// Pushing a subdivided polygon to its limit positions gives points exactly on the runtime curve.
std::vector<glm::dvec3> limit_positions(const std::vector<glm::dvec3>& polygon, bool closed, SubdivisionScheme scheme);

}  // namespace pathrail
