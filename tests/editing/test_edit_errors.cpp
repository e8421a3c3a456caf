// Bad edits are errors that name the edit, and leave the editor's path, frames and raw path as
// they were.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "pathrail/tools/path_editor.hpp"

using namespace pathrail;

namespace {

RawPath line_path(PathKind kind, int count) {
  RawPath raw;
  raw.name = "p";
  raw.kind = kind;
  for (int i = 0; i < count; ++i) raw.points.push_back(glm::dvec3(i, 0.5 * (i % 2), 0));
  return raw;
}

void check_refused(PathEditor&, const Status& s, ErrorCode code, const std::string& names) {
  INFO(s.message());
  CHECK_FALSE(s);
  CHECK(s.code() == code);
  CHECK(s.message().find(names) != std::string::npos);
}

}  // namespace

TEST_CASE("bad edits name the edit and change nothing") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Result<PathEditor> made = PathEditor::create(line_path(PathKind::kCatmullRom, 12));
  REQUIRE(made);
  PathEditor& e = *made;
  const auto path = e.path();
  const auto frames = e.frames();
  const RawPath raw = e.raw();
  check_refused(e, e.move_point(12, {0, 0, 0}), ErrorCode::kOutOfRange, "edit: move point 12");
  check_refused(e, e.move_point(3, {nan, 0, 0}), ErrorCode::kNotFinite, "edit: move point 3");
  check_refused(e, e.move_point(3, {INFINITY, 0, 0}), ErrorCode::kNotFinite, "edit: move point 3");
  check_refused(e, e.move_point(3, raw.points[2]), ErrorCode::kRepeatedPoint, "edit: move point 3");
  check_refused(e, e.insert_point(13, {1, 1, 1}), ErrorCode::kOutOfRange, "edit: insert point 13");
  check_refused(e, e.insert_point(4, raw.points[3]), ErrorCode::kRepeatedPoint, "edit: insert point 4");
  check_refused(e, e.remove_point(40), ErrorCode::kOutOfRange, "edit: remove point 40");
  check_refused(e, e.set_time(0, 1.0), ErrorCode::kUnsupported, "edit: set time 0");
  check_refused(e, e.set_tangent(0, {1, 0, 0}), ErrorCode::kUnsupported, "edit: set tangent 0");
  check_refused(e, e.insert_at_distance(nan), ErrorCode::kNotFinite, "edit: insert at distance");
  check_refused(e, e.insert_at_distance(-1.0), ErrorCode::kOutOfRange, "edit: insert at distance");
  check_refused(e, e.insert_at_distance(1e9), ErrorCode::kOutOfRange, "edit: insert at distance");
  // Finite but too large: the re-bake refuses it (the numbers overflow), and the edit is undone.
  check_refused(e, e.move_point(3, {1e300, 0, 0}), ErrorCode::kOutOfRange, "edit: move point");
  check_refused(e, e.insert_point(4, {0, -1e300, 0}), ErrorCode::kOutOfRange, "edit: insert point");
  CHECK(e.path().get() == path.get());
  CHECK(e.frames().get() == frames.get());
  CHECK(e.raw().points == raw.points);
}

TEST_CASE("removing below the kind's minimum is refused") {
  Result<PathEditor> two = PathEditor::create(line_path(PathKind::kLinear, 2));
  REQUIRE(two);
  check_refused(*two, two->remove_point(0), ErrorCode::kTooFewPoints, "edit: remove point 0");
  RawPath bezier = line_path(PathKind::kLinear, 4);
  bezier.kind = PathKind::kBezier;
  Result<PathEditor> one_segment = PathEditor::create(bezier);
  REQUIRE(one_segment);
  check_refused(*one_segment, one_segment->remove_point(1), ErrorCode::kTooFewPoints, "edit: remove point 1");
  check_refused(*one_segment, one_segment->insert_point(0, {0, 0, 0}), ErrorCode::kOutOfRange, "edit: insert point 0");
}

TEST_CASE("times that stop increasing are refused, naming the knot") {
  RawPath raw = line_path(PathKind::kCatmullRom, 10);
  raw.alpha = 0.0;
  for (int i = 0; i < 10; ++i) raw.times.push_back(0.5 * i);
  Result<PathEditor> e = PathEditor::create(raw);
  REQUIRE(e);
  const auto path = e->path();
  check_refused(*e, e->set_time(4, 1.5), ErrorCode::kNotIncreasing, "edit: set time 4");
  check_refused(*e, e->set_time(4, 2.5), ErrorCode::kNotIncreasing, "edit: set time 4");
  check_refused(*e, e->set_time(4, NAN), ErrorCode::kNotFinite, "edit: set time 4");
  check_refused(*e, e->insert_point(4, {3.5, 2, 0}, 0.2), ErrorCode::kNotIncreasing, "edit: insert point 4");
  CHECK(e->path().get() == path.get());
  REQUIRE(e->set_time(4, 1.9));
  CHECK(e->raw().times[4] == 1.9);
  REQUIRE(e->insert_point(4, {3.5, 2, 0}));  // halfway in time by default
  CHECK(e->raw().times[4] == 0.5 * (1.5 + 1.9));
}

TEST_CASE("a 2D path keeps z = 0") {
  RawPath raw = line_path(PathKind::kLinear, 10);
  raw.dimensions = 2;
  Result<PathEditor> e = PathEditor::create(raw);
  REQUIRE(e);
  check_refused(*e, e->move_point(2, {1, 1, 1}), ErrorCode::kOutOfRange, "edit: move point 2");
}

TEST_CASE("rebuild_path and ArcLengthTable::replaced refuse a change that does not fit the path") {
  const RawPath raw = line_path(PathKind::kLinear, 12);
  Result<BakedPath> path = build_path(raw);
  REQUIRE(path);
  // The raw path has 11 segments: replacing 2 by 3 would make 12.
  const Result<BakedPath> mismatched = rebuild_path(*path, raw, SegmentChange{4, 2, 3});
  CHECK_FALSE(mismatched);
  CHECK(mismatched.status().code() == ErrorCode::kOutOfRange);
  CHECK_FALSE(rebuild_path(*path, raw, SegmentChange{10, 3, 3}));  // past the end
  const Result<ArcLengthTable> past =
      ArcLengthTable::replaced(path->arc_length_table(), 12, 0, {}, ArcLengthOptions{});
  CHECK_FALSE(past);
  CHECK(past.status().code() == ErrorCode::kOutOfRange);
  // A change that fits re-bakes those segments only and gives the full build's length.
  const Result<BakedPath> same = rebuild_path(*path, raw, SegmentChange{4, 2, 2});
  REQUIRE(same);
  CHECK(same->length() == path->length());
}
