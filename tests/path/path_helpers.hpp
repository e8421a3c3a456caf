// Small builders and the arc-length reference of the path tests.
#pragma once

#include "fixtures/quadrature_oracle.hpp"
#include "path_builders.hpp"
#include "test_helpers.hpp"

using pathrail_test::bake;
using pathrail_test::make_path;

/// Reference distance from the start to a location, by the fixtures' Gauss-Kronrod oracle.
inline double reference_distance(const pathrail::BakedPath& path, pathrail::SegmentLocation at, double tol = 1e-14) {
  double d = 0.0;
  for (std::size_t i = 0; i < at.segment; ++i) d += pathrail_fixtures::gk_length(path.segments()[i], 0.0, 1.0, tol);
  return d + pathrail_fixtures::gk_length(path.segments()[at.segment], 0.0, at.u, tol);
}
