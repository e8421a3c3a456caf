// PathEditor under random sequences of edits on random paths of every kind, open and closed: after
// every edit the path and its frames are bit for bit a full build of the edited raw path, and the
// edited raw path is valid. Also: the untouched chunks are shared, not copied, and an edit re-bakes
// only the segments its kind's rule reads.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "edit_checks.hpp"
#include "fixtures/random_paths.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/tools/path_editor.hpp"

using namespace pathrail;
using namespace pathrail_fixtures;
using editing::check_same_frames;
using editing::check_same_path;

namespace {

int scaled(int count) {
  const char* scale = std::getenv("PATHRAIL_PROPERTY_SCALE");
  const int k = scale ? std::max(1, std::atoi(scale)) : 1;
  return count * k;
}

// One random edit; returns what it tried (for the failure message).
std::string random_edit(PathEditor& e, Random& rng, Status* status) {
  const RawPath& raw = e.raw();
  const std::size_t n = raw.points.size();
  const int op = uniform_int(rng, 0, 6);
  const std::size_t i = static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(n)));
  const glm::dvec3 p = raw.points[std::min(i, n - 1)] + random_point(rng, 3.0);
  const glm::dvec3 p2 = raw.dimensions == 2 ? glm::dvec3(p.x, p.y, 0.0) : p;
  switch (op) {
    case 0:
    case 1: *status = e.move_point(std::min(i, n - 1), p2); return "move " + std::to_string(i);
    case 2: *status = e.insert_point(i, p2); return "insert " + std::to_string(i);
    case 3: *status = e.remove_point(std::min(i, n - 1)); return "remove " + std::to_string(i);
    case 4: *status = e.insert_at_distance(uniform(rng, 0.01, 0.99) * e.path()->length()); return "insert at distance";
    case 5:
      if (!raw.times.empty()) {
        const std::size_t k = std::min(i, raw.times.size() - 1);
        const double lo = k > 0 ? raw.times[k - 1] : raw.times[k] - 1.0;
        const double hi = k + 1 < raw.times.size() ? raw.times[k + 1] : raw.times[k] + 1.0;
        *status = e.set_time(k, uniform(rng, lo, hi));
        return "set time " + std::to_string(k);
      }
      [[fallthrough]];
    default:
      if (!raw.tangents.empty()) {
        *status = e.set_tangent(std::min(i, n - 1), random_point(rng, 5.0));
        return "set tangent";
      }
      if (!raw.in_tangents.empty()) {
        *status = uniform_int(rng, 0, 1) ? e.set_in_tangent(std::min(i, n - 1), random_point(rng, 5.0))
                                         : e.set_out_tangent(std::min(i, n - 1), random_point(rng, 5.0));
        return "set in/out tangent";
      }
      *status = e.move_point(std::min(i, n - 1), p2);
      return "move " + std::to_string(i);
  }
}

}  // namespace

TEST_CASE("random edits of every kind give the full build's path and frames, bit for bit") {
  const PathKind kinds[] = {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier,
                            PathKind::kBSpline,    PathKind::kLinear,  PathKind::kStep};
  Random rng(20261218);
  int edits = 0, refused = 0;
  for (PathKind kind : kinds) {
    for (int path_index = 0; path_index < scaled(10); ++path_index) {
      const RawPath raw = random_raw_path(rng, kind, path_index % 3 == 0 ? 3 : 9, path_index % 3 == 0 ? 8 : 40);
      Result<PathEditor> editor = PathEditor::create(raw);
      REQUIRE(editor);
      for (int k = 0; k < 12; ++k) {
        const RawPath before = editor->raw();
        const std::shared_ptr<const BakedPath> path_before = editor->path();
        Status status;
        const std::string what = random_edit(*editor, rng, &status);
        INFO(path_kind_name(kind), " path ", path_index, " edit ", k, ": ", what, " -> ", status.message());
        if (!status) {
          ++refused;
          CHECK(editor->path().get() == path_before.get());  // a refused edit changes nothing
          CHECK(editor->raw().points == before.points);
          continue;
        }
        ++edits;
        REQUIRE(editor->raw().validate());
        Result<BakedPath> full = build_path(editor->raw());
        REQUIRE(full);
        check_same_path(*editor->path(), *full, rng);
        const RotationMinimizingFrames frames(*full, kFrameTableUp);
        check_same_frames(*editor->frames(), frames, *full, rng);
      }
    }
  }
  MESSAGE(edits, " edits checked, ", refused, " refused");
  CHECK(edits > 400);
}

TEST_CASE("an edit of a long path re-bakes only the segments its rule reads and shares the other chunks") {
  Random rng(7);
  RawPath raw;
  raw.name = "long";
  raw.kind = PathKind::kCatmullRom;
  glm::dvec3 at(0.0);
  for (int i = 0; i < 2000; ++i) {
    at += glm::dvec3(1.0 + uniform(rng, 0.0, 1.0), uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0));
    raw.points.push_back(at);
  }
  Result<PathEditor> editor = PathEditor::create(raw);
  REQUIRE(editor);
  const std::shared_ptr<const BakedPath> before = editor->path();
  const std::shared_ptr<const RotationMinimizingFrames> frames_before = editor->frames();
  REQUIRE(editor->move_point(1000, raw.points[1000] + glm::dvec3(0, 2, 0)));
  CHECK(editor->last_rebaked_segments() == 4);
  const ArcLengthTable& a = editor->path()->arc_length_table();
  const ArcLengthTable& b = before->arc_length_table();
  REQUIRE(a.chunk_count() == b.chunk_count());
  std::size_t shared = 0;
  for (std::size_t c = 0; c < a.chunk_count(); ++c) shared += a.shares_chunk(c, b, c) ? 1 : 0;
  CHECK(shared + 2 >= a.chunk_count());
  std::size_t frames_shared = 0;
  for (std::size_t c = 0; c < editor->frames()->chunk_count(); ++c)
    frames_shared += editor->frames()->shares_chunk(c, *frames_before, c) ? 1 : 0;
  CHECK(frames_shared + 2 >= frames_before->chunk_count());
  // The old path is untouched: it still matches a full build of the raw path it came from.
  Result<BakedPath> old_full = build_path(raw);
  REQUIRE(old_full);
  check_same_path(*before, *old_full, rng);
  // Insert and remove keep the chunks after the edit too (they shift, not copy).
  REQUIRE(editor->insert_point(500, raw.points[500] + glm::dvec3(0.3, 0.5, 0)));
  CHECK(editor->last_rebaked_segments() == 4);
  REQUIRE(editor->remove_point(1500));
  CHECK(editor->last_rebaked_segments() == 3);
  Result<BakedPath> full = build_path(editor->raw());
  REQUIRE(full);
  check_same_path(*editor->path(), *full, rng);
  check_same_frames(*editor->frames(), RotationMinimizingFrames(*full, kFrameTableUp), *full, rng);
}

TEST_CASE("insert at distance keeps a linear, a Bezier and a timed Hermite path's shape exactly") {
  Random rng(11);
  for (PathKind kind : {PathKind::kLinear, PathKind::kBezier, PathKind::kHermite}) {
    for (int trial = 0; trial < 20; ++trial) {
      RawPath raw = random_raw_path(rng, kind, 9, 20);
      if (kind == PathKind::kHermite && (raw.times.empty() || (raw.tangents.empty() && raw.in_tangents.empty()))) continue;
      Result<PathEditor> editor = PathEditor::create(raw);
      REQUIRE(editor);
      const std::shared_ptr<const BakedPath> before = editor->path();
      const double d = uniform(rng, 0.05, 0.95) * before->length();
      REQUIRE(editor->insert_at_distance(d));
      const BakedPath& after = *editor->path();
      CHECK(after.segment_count() == before->segment_count() + 1);
      // The same curve: positions at the same distances agree to the table's accuracy.
      for (int k = 0; k <= 50; ++k) {
        const double s = before->length() * k / 50.0;
        const glm::dvec3 a = before->position(before->locate_distance_exact(s));
        const glm::dvec3 b = after.position(after.locate_distance_exact(s));
        CHECK(glm::length(a - b) <= 1e-7 * std::max(1.0, before->length()));
      }
      CHECK(std::fabs(after.length() - before->length()) <= 1e-11 * before->length());
    }
  }
}

TEST_CASE("many inserts and removes in one place grow, split and shrink its chunks, bit for bit a full build") {
  Random rng(99);
  for (bool closed : {false, true}) {
    RawPath raw;
    raw.name = closed ? "loop" : "line";
    raw.kind = PathKind::kCatmullRom;
    raw.closed = closed;
    for (int i = 0; i < 200; ++i) {
      const double a = 6.283185307179586 * i / 200.0;
      raw.points.push_back(glm::dvec3(100.0 * std::cos(a), uniform(rng, -3.0, 3.0), 100.0 * std::sin(a)));
    }
    Result<PathEditor> editor = PathEditor::create(raw);
    REQUIRE(editor);
    for (int k = 0; k < 160; ++k) {
      const std::size_t n = editor->raw().points.size();
      Status s;
      if (k < 100) {
        // Into the same chunk again and again: it grows past its split size.
        const glm::dvec3 a = editor->raw().points[60], b = editor->raw().points[61];
        s = editor->insert_point(61, 0.5 * (a + b) + glm::dvec3(0.0, uniform(rng, -0.5, 0.5), 0.0));
      } else {
        s = editor->remove_point(k % 2 == 0 ? 61 : n - 1 - static_cast<std::size_t>(k % 7));
      }
      INFO("closed ", closed, " edit ", k, ": ", s.message());
      REQUIRE(s);
      // 100 more segments in one place: split into chunks of at most 32, not one long chunk.
      if (k == 99) CHECK(editor->path()->arc_length_table().chunk_count() >= 13 + 100 / 32);
      if (k % 20 == 19 || k == 159) {
        Result<BakedPath> full = build_path(editor->raw());
        REQUIRE(full);
        check_same_path(*editor->path(), *full, rng);
        check_same_frames(*editor->frames(), RotationMinimizingFrames(*full, kFrameTableUp), *full, rng);
      }
    }
  }
}
