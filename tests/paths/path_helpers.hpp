// Small builders for path tests.
#pragma once

#include <initializer_list>

#include "pathrail/path/path_builder.hpp"
#include "test_helpers.hpp"

inline pathrail::RawPath make_path(pathrail::PathKind kind, std::initializer_list<glm::dvec3> points, bool closed = false) {
  pathrail::RawPath raw;
  raw.name = "p";
  raw.kind = kind;
  raw.points = points;
  raw.closed = closed;
  return raw;
}

/// Builds and REQUIREs success.
inline pathrail::BakedPath bake(const pathrail::RawPath& raw) {
  pathrail::Result<pathrail::BakedPath> built = pathrail::build_path(raw);
  INFO(built.status().to_string());
  REQUIRE(built.ok());
  return std::move(built).value();
}
