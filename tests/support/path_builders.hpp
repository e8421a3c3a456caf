// Building paths in tests: a raw path from a kind and points, and a bake that REQUIREs success and
// prints the status when it fails.
#pragma once

#include <initializer_list>
#include <string>

#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

namespace pathrail_test {

/// A raw path of `kind` through `points`, named "p".
inline pathrail::RawPath make_path(pathrail::PathKind kind, std::initializer_list<glm::dvec3> points, bool closed = false) {
  pathrail::RawPath raw;
  raw.name = "p";
  raw.kind = kind;
  raw.points = points;
  raw.closed = closed;
  return raw;
}

/// Builds `raw` with `options` and REQUIREs success.
inline pathrail::BakedPath bake(const pathrail::RawPath& raw, const pathrail::BuildOptions& options = {}) {
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(raw, options);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}

}  // namespace pathrail_test
