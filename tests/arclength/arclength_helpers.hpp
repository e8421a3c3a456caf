#pragma once

#include "fixtures/quadrature_oracle.hpp"
#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

/// Reference distance from the start to a location, by the test's own Gauss-Kronrod oracle.
inline double reference_distance(const pathrail::BakedPath& path, pathrail::SegmentLocation at, double tol = 1e-14) {
  double d = 0.0;
  for (std::size_t i = 0; i < at.segment; ++i) d += pathrail_fixtures::gk_length(path.segments()[i], 0.0, 1.0, tol);
  return d + pathrail_fixtures::gk_length(path.segments()[at.segment], 0.0, at.u, tol);
}

inline pathrail::BakedPath bake_path(const pathrail::RawPath& raw, const pathrail::BuildOptions& options = {}) {
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(raw, options);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}
