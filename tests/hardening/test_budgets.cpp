// Budgets on what grows with a product of input sizes (docs/bad-input.md, "Budgets"): rails x path
// segments in build_rail_set, a follow rail's samples x path segments, and the flattened
// polyline's vertices. Each is tested at the budget (built, unchanged) and one over (kLimitExceeded
// at its location, before or while the work runs), and on the hostile case that motivated it.
#include <chrono>
#include <string>
#include <vector>

#include "path_builders.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/tools/flatten.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using pathrail_test::bake;
using pathrail_test::make_path;

namespace {

RawRail speed_rail(const std::string& name, const std::string& path, double speed = 1.0) {
  RawRail r;
  r.name = name;
  r.path = path;
  r.timing.mode = TimingMode::kSpeed;
  r.timing.speed = speed;
  return r;
}

RawPath line_path(const std::string& name, std::size_t points, double step = 1.0) {
  RawPath p;
  p.name = name;
  p.kind = PathKind::kLinear;
  for (std::size_t i = 0; i < points; ++i) p.points.push_back({step * static_cast<double>(i), 0.0, 0.0});
  return p;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("budget: rails x segments, at max_rail_segments built, one over refused at /rails before baking") {
  const std::vector<RawPath> paths = {line_path("p", 4)};  // 3 segments
  std::vector<RawRail> rails;
  for (int i = 0; i < 4; ++i) rails.push_back(speed_rail("r" + std::to_string(i), "p"));
  BuildOptions options;
  options.max_rail_segments = 12;
  Result<RailSet> at = build_rail_set(paths, rails, options);
  INFO(at.status().to_string());
  CHECK(at.ok());
  options.max_rail_segments = 11;
  Result<RailSet> over = build_rail_set(paths, rails, options);
  REQUIRE_FALSE(over.ok());
  CHECK(over.status().code() == ErrorCode::kLimitExceeded);
  CHECK(over.status().location() == "/rails");
  CHECK(contains(over.status().message(), "4 rails x 3 segments = 12 rail segments, more than the budget of 11"));
  // Only the rails built count: one wanted rail fits a budget of 3.
  options.max_rail_segments = 3;
  CHECK(build_rail_set(paths, rails, std::vector<std::size_t>{2}, options).ok());
}

TEST_CASE("budget: 65,536 rails on one 2,000-point path are refused by the default budget at once") {
  std::vector<RawPath> paths = {line_path("p", 2000)};
  std::vector<RawRail> rails;
  for (int i = 0; i < 65536; ++i) rails.push_back(speed_rail("r" + std::to_string(i), "p"));
  const auto start = std::chrono::steady_clock::now();
  Result<RailSet> set = build_rail_set(paths, rails);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE_FALSE(set.ok());
  CHECK(set.status().code() == ErrorCode::kLimitExceeded);
  CHECK(contains(set.status().message(), "65536 rails x 1999 segments = 131006464 rail segments"));
  CHECK(seconds < 5.0);  // refused before any rail is baked (baking them took minutes and gigabytes)
}

TEST_CASE("budget: a follow rail's samples x segments, at max_follow_work built, one over refused at timing/rate") {
  // The target runs 10 s (10 units at speed 1); 10 Hz gives 100 steps, 102 samples counted; the
  // follow rail's path has 3 segments: 306 tracker steps.
  const std::vector<RawPath> paths = {line_path("t", 11), line_path("d", 4, 3.0)};
  RawRail follow;
  follow.name = "f";
  follow.path = "d";
  follow.timing.mode = TimingMode::kFollow;
  follow.timing.target_rail = "runner";
  follow.timing.has_rate = true;
  follow.timing.rate = 10.0;
  const std::vector<RawRail> rails = {speed_rail("runner", "t"), follow};
  BuildOptions options;
  options.max_follow_work = 306.0;
  Result<RailSet> at = build_rail_set(paths, rails, options);
  INFO(at.status().to_string());
  CHECK(at.ok());
  options.max_follow_work = 305.0;
  Result<RailSet> over = build_rail_set(paths, rails, options);
  REQUIRE_FALSE(over.ok());
  CHECK(over.status().code() == ErrorCode::kLimitExceeded);
  CHECK(over.status().location() == "/rails/1/timing/rate");
  CHECK(contains(over.status().message(), "102 samples (rate x duration) on a path of 3 segments: 306 tracker steps"));
}

TEST_CASE("budget: flatten_path's vertices, at max_points the same polyline, one over kLimitExceeded") {
  const BakedPath path = bake(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 2, 0}, {2, -2, 0}, {3, 0, 0}, {4, 3, 0}, {5, 0, 1}, {6, 0, 0}}));
  FlattenOptions options;
  options.tolerance = 1e-4;
  Result<Polyline> free = flatten_path(path, options);
  REQUIRE(free.ok());
  const std::size_t n = free->points.size();
  REQUIRE(n > 10);
  options.max_points = n;
  Result<Polyline> at = flatten_path(path, options);
  REQUIRE(at.ok());
  CHECK(at->points == free->points);
  CHECK(at->params == free->params);
  options.max_points = n - 1;
  Result<Polyline> over = flatten_path(path, options);
  REQUIRE_FALSE(over.ok());
  CHECK(over.status().code() == ErrorCode::kLimitExceeded);
  CHECK(over.status().location() == "max_points");
  // Uniform sampling is counted before it is made.
  CHECK(uniform_point_count(path, 1e-4) > 1);
  CHECK(flatten_path_uniform(path, 1e-4, uniform_point_count(path, 1e-4)).ok());
  CHECK(flatten_path_uniform(path, 1e-4, uniform_point_count(path, 1e-4) - 1).status().code() == ErrorCode::kLimitExceeded);
}

TEST_CASE("budget: flattening to 1e-300 at depth 40 stops at the default budget instead of taking gigabytes") {
  const BakedPath path = bake(make_path(PathKind::kBezier, {{0, 0, 0}, {1, 2, 0}, {2, -2, 0}, {3, 0, 0}}));
  FlattenOptions options;
  options.tolerance = 1e-300;
  options.max_depth = 40;
  const auto start = std::chrono::steady_clock::now();
  Result<Polyline> line = flatten_path(path, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE_FALSE(line.ok());
  CHECK(line.status().code() == ErrorCode::kLimitExceeded);
  CHECK(seconds < 10.0);
  CHECK(flatten_path_uniform(path, 1e-300).status().code() == ErrorCode::kLimitExceeded);
  // flatten_segment stops at the budget too (it reports the rules as not met).
  std::vector<glm::dvec3> out;
  options.max_points = 1000;
  CHECK_FALSE(flatten_segment(path.segments()[0], options, &out));
  CHECK(out.size() == 1000);
}
