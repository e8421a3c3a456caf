// The accuracy reference: arc length by adaptive Gauss-Kronrod 7/15 of |p'(u)| to 1e-13 (written
// here from the textbook nodes, independent of the library's Gauss-Legendre), and the spacing error
// of a sequence of locations that a method claims are equally spaced in distance.
#pragma once

#include <cstddef>
#include <vector>

#include "pathrail/path/baked_path.hpp"
#include "pathrail/path/bezier.hpp"

namespace pathrail_bench {

/// Length of s over [a, b] (a <= b) to about `tolerance` absolute.
double gk_length(const pathrail::BezierSegment& s, double a, double b, double tolerance);

/// Reference lengths of every segment (relative 1e-13) and their total.
struct ReferenceLengths {
  std::vector<double> segment;
  double total = 0.0;
};
ReferenceLengths reference_lengths(const std::vector<pathrail::BezierSegment>& segments);

/// Spacing error of M + 1 locations meant to sit at distances k L / M: over the M gaps, the true
/// arc length between consecutive locations (integrated gap by gap, so no cancellation) relative
/// to L / M, minus 1. A gap that goes backwards counts as negative length.
struct SpacingError {
  double max = 0.0;
  double p999 = 0.0;
  double rms = 0.0;
  std::size_t backwards = 0;  // gaps with negative length
};
SpacingError spacing_error(const std::vector<pathrail::BezierSegment>& segments, const ReferenceLengths& reference,
                           const std::vector<pathrail::SegmentLocation>& locations);

}  // namespace pathrail_bench
