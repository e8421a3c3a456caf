#include "json_test_helpers.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pathrail/path/path_builder.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "random_paths.hpp"

using namespace pathrail;

namespace pathrail_test {

namespace {

std::string text_of(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// Collects the first difference.
struct Diff {
  std::string first;
  void note(const std::string& where, const std::string& what) {
    if (first.empty()) first = where + ": " + what;
  }
  void num(const std::string& where, double a, double b) {
    if (std::memcmp(&a, &b, sizeof a) != 0) note(where, text_of(a) + " vs " + text_of(b));
  }
  void vec(const std::string& where, const glm::dvec3& a, const glm::dvec3& b) {
    num(where + ".x", a.x, b.x);
    num(where + ".y", a.y, b.y);
    num(where + ".z", a.z, b.z);
  }
  template <typename T>
  void same(const std::string& where, const T& a, const T& b) {
    if (!(a == b)) note(where, "differ");
  }
  void vecs(const std::string& where, const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    if (a.size() != b.size()) return note(where, "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) vec(where + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void nums(const std::string& where, const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return note(where, "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) num(where + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void pairs(const std::string& where, const std::vector<std::pair<double, double>>& a,
             const std::vector<std::pair<double, double>>& b) {
    if (a.size() != b.size()) return note(where, "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      num(where + "[" + std::to_string(i) + "].first", a[i].first, b[i].first);
      num(where + "[" + std::to_string(i) + "].second", a[i].second, b[i].second);
    }
  }
  void value(const std::string& where, double a, double b) { num(where, a, b); }
  void value(const std::string& where, const glm::dvec3& a, const glm::dvec3& b) { vec(where, a, b); }
  void anchor(const std::string& where, const KeyAnchor& a, const KeyAnchor& b) {
    same(where + ".kind", a.kind, b.kind);
    if (a.kind == KeyAnchor::Kind::kKnot) same(where + ".knot", a.knot, b.knot);
    if (a.kind == KeyAnchor::Kind::kRatio) num(where + ".ratio", a.ratio, b.ratio);
  }
  // Roll, scale or yfov keys with their anchors.
  template <typename V>
  void keys(const std::string& where, const std::vector<std::pair<double, V>>& a, const std::vector<KeyAnchor>& aa,
            const std::vector<std::pair<double, V>>& b, const std::vector<KeyAnchor>& ba) {
    if (a.size() != b.size()) return note(where, "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      const KeyAnchor x = anchor_of(aa, i), y = anchor_of(ba, i);
      anchor(w + ".anchor", x, y);
      if (x.kind == KeyAnchor::Kind::kDistance) num(w + ".first", a[i].first, b[i].first);
      value(w + ".second", a[i].second, b[i].second);
    }
  }
  void channels(const std::string& where, const RailChannels& a, const RailChannels& b) {
    const std::pair<const char*, const TimeChannel RailChannels::*> list[] = {
        {"rotation", &RailChannels::rotation}, {"scale", &RailChannels::scale}, {"yfov", &RailChannels::yfov},
        {"znear", &RailChannels::znear},       {"zfar", &RailChannels::zfar}};
    for (const auto& [name, member] : list) {
      const TimeChannel& x = a.*member;
      const TimeChannel& y = b.*member;
      same(where + "." + name + ".interpolation", x.interpolation, y.interpolation);
      nums(where + "." + name + ".times", x.times, y.times);
      nums(where + "." + name + ".values", x.values, y.values);
    }
  }
  void markers(const std::string& where, const std::vector<RailMarker>& a, const std::vector<RailMarker>& b) {
    if (a.size() != b.size()) return note(where, "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      same(w + ".name", a[i].name, b[i].name);
      same(w + ".key", a[i].key, b[i].key);
      same(w + ".ratio.has_value", a[i].ratio.has_value(), b[i].ratio.has_value());
      if (a[i].ratio && b[i].ratio) num(w + ".ratio", *a[i].ratio, *b[i].ratio);
      if (!a[i].key && !a[i].ratio) num(w + ".distance", a[i].distance, b[i].distance);
    }
  }
};

void compare_path(Diff& d, const std::string& w, const RawPath& a, const RawPath& b) {
  d.same(w + ".name", a.name, b.name);
  d.same(w + ".kind", a.kind, b.kind);
  d.same(w + ".closed", a.closed, b.closed);
  d.same(w + ".dimensions", a.dimensions, b.dimensions);
  d.vecs(w + ".points", a.points, b.points);
  d.nums(w + ".times", a.times, b.times);
  // A catmull-rom path with times does not use (and the file cannot hold) alpha unless it was given.
  const bool alpha_unused = a.kind != PathKind::kCatmullRom || (!a.times.empty() && !a.alpha_given);
  if (!alpha_unused) d.num(w + ".alpha", a.alpha, b.alpha);
  d.same(w + ".alpha_given", a.alpha_given, b.alpha_given);
  d.num(w + ".tension", a.tension, b.tension);
  d.same(w + ".ends", a.ends, b.ends);
  d.vecs(w + ".tangents", a.tangents, b.tangents);
  d.vecs(w + ".in_tangents", a.in_tangents, b.in_tangents);
  d.vecs(w + ".out_tangents", a.out_tangents, b.out_tangents);
}

void compare_rail(Diff& d, const std::string& w, const RawRail& a, const RawRail& b) {
  d.same(w + ".name", a.name, b.name);
  d.same(w + ".path", a.path, b.path);
  const RailTiming &ta = a.timing, &tb = b.timing;
  d.same(w + ".timing.mode", ta.mode, tb.mode);
  d.num(w + ".timing.speed", ta.speed, tb.speed);
  d.num(w + ".timing.duration", ta.duration, tb.duration);
  d.same(w + ".timing.ease.kind", ta.ease.kind, tb.ease.kind);
  for (std::size_t i = 0; i < 4; ++i) d.num(w + ".timing.ease.bezier[" + std::to_string(i) + "]", ta.ease.bezier[i], tb.ease.bezier[i]);
  d.same(w + ".timing.ease.name", ta.ease.name, tb.ease.name);
  d.pairs(w + ".timing.distance_keys", ta.distance_keys, tb.distance_keys);
  // Profile timing (extension).
  d.num(w + ".timing.max_speed", ta.max_speed, tb.max_speed);
  d.num(w + ".timing.max_acceleration", ta.max_acceleration, tb.max_acceleration);
  d.same(w + ".timing.has_max_jerk", ta.has_max_jerk, tb.has_max_jerk);
  d.num(w + ".timing.max_jerk", ta.max_jerk, tb.max_jerk);
  d.same(w + ".timing.has_max_lateral_acceleration", ta.has_max_lateral_acceleration, tb.has_max_lateral_acceleration);
  d.num(w + ".timing.max_lateral_acceleration", ta.max_lateral_acceleration, tb.max_lateral_acceleration);
  // Follow timing (extension).
  d.same(w + ".timing.target_rail", ta.target_rail, tb.target_rail);
  d.num(w + ".timing.smoothing_time", ta.smoothing_time, tb.smoothing_time);
  d.same(w + ".timing.has_max_speed", ta.has_max_speed, tb.has_max_speed);
  d.same(w + ".timing.has_rate", ta.has_rate, tb.has_rate);
  d.num(w + ".timing.rate", ta.rate, tb.rate);
  d.same(w + ".timing.has_window", ta.has_window, tb.has_window);
  d.num(w + ".timing.window", ta.window, tb.window);
  d.num(w + ".timing.start", ta.start, tb.start);
  d.same(w + ".timing.start_given", ta.start_given, tb.start_given);
  d.same(w + ".wrap", a.wrap, b.wrap);
  const RailOrientation &oa = a.orientation, &ob = b.orientation;
  d.same(w + ".orientation.mode", oa.mode, ob.mode);
  d.vec(w + ".orientation.up", oa.up, ob.up);
  d.same(w + ".orientation.forward", oa.forward, ob.forward);
  d.same(w + ".orientation.has_target", oa.has_target, ob.has_target);
  d.vec(w + ".orientation.target", oa.target, ob.target);
  d.same(w + ".orientation.target_rail", oa.target_rail, ob.target_rail);
  if (oa.rotations.size() != ob.rotations.size()) {
    d.note(w + ".orientation.rotations", "sizes differ");
  } else {
    for (std::size_t i = 0; i < oa.rotations.size(); ++i) {
      const std::string r = w + ".orientation.rotations[" + std::to_string(i) + "]";
      d.num(r + ".x", oa.rotations[i].x, ob.rotations[i].x);
      d.num(r + ".y", oa.rotations[i].y, ob.rotations[i].y);
      d.num(r + ".z", oa.rotations[i].z, ob.rotations[i].z);
      d.num(r + ".w", oa.rotations[i].w, ob.rotations[i].w);
    }
  }
  d.same(w + ".orientation.interpolation", oa.interpolation, ob.interpolation);
  d.keys(w + ".roll", a.roll, a.roll_anchors, b.roll, b.roll_anchors);
  d.keys(w + ".scale", a.scale, a.scale_anchors, b.scale, b.scale_anchors);
  d.same(w + ".has_camera", a.has_camera, b.has_camera);
  d.num(w + ".camera.yfov", a.camera.yfov, b.camera.yfov);
  d.num(w + ".camera.znear", a.camera.znear, b.camera.znear);
  d.num(w + ".camera.zfar", a.camera.zfar, b.camera.zfar);
  d.keys(w + ".camera.yfov_keys", a.camera.yfov_keys, a.camera.yfov_anchors, b.camera.yfov_keys, b.camera.yfov_anchors);
  d.markers(w + ".markers", a.markers, b.markers);
  d.channels(w + ".channels", a.channels, b.channels);
}

glm::dquat random_unit_quat(Random& rng) {
  for (;;) {
    const double x = uniform(rng, -1, 1), y = uniform(rng, -1, 1), z = uniform(rng, -1, 1), w = uniform(rng, -1, 1);
    const double n = std::sqrt(x * x + y * y + z * z + w * w);
    if (n > 0.1 && n <= 1.0) return glm::dquat(w / n, x / n, y / n, z / n);
  }
}

// k sorted distinct distances in [0, length] (k <= 1 when the length is 0).
std::vector<double> random_distances(Random& rng, double length, int k) {
  std::vector<double> d;
  if (length <= 0.0) {
    if (k > 0) d.push_back(0.0);
    return d;
  }
  double at = 0.0;
  for (int i = 0; i < k; ++i) {
    at += uniform(rng, 0.0, length / k);
    if (i == 0 && uniform_int(rng, 0, 3) == 0) at = 0.0;  // sometimes exactly at the start
    if (!d.empty() && !(at > d.back())) continue;
    d.push_back(at);
  }
  if (!d.empty() && uniform_int(rng, 0, 3) == 0) d.back() = length;  // sometimes exactly at the end
  if (d.size() >= 2 && !(d.back() > d[d.size() - 2])) d.pop_back();
  return d;
}

// Version 2: some keys of a list placed by knot or ratio instead, then the ones that would not
// land strictly after the previous one dropped (a knot or ratio key's pair distance is 0, as read).
template <typename V>
void anchor_some(Random& rng, const BakedPath& path, std::vector<std::pair<double, V>>* keys,
                 std::vector<KeyAnchor>* anchors) {
  struct Key {
    double at;
    KeyAnchor anchor;
    V value;
  };
  const std::vector<double>& knots = path.cumulative_lengths();
  const double length = path.length();
  std::vector<Key> all;
  for (const auto& k : *keys) {
    Key key{k.first, KeyAnchor::at_distance(), k.second};
    const int how = uniform_int(rng, 0, 2);
    if (how == 1) {
      key.anchor = KeyAnchor::at_knot(static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(knots.size()) - 1)));
      key.at = knots[key.anchor.knot];
    } else if (how == 2) {
      const double r = length > 0.0 && uniform_int(rng, 0, 1) ? k.first / length : uniform(rng, 0.0, 1.0);
      key.anchor = KeyAnchor::at_ratio(r);
      key.at = r * length;
    }
    all.push_back(key);
  }
  std::stable_sort(all.begin(), all.end(), [](const Key& a, const Key& b) { return a.at < b.at; });
  keys->clear();
  anchors->clear();
  double last = 0.0;
  for (const Key& k : all) {
    if (!keys->empty() && !(k.at > last)) continue;
    last = k.at;
    keys->emplace_back(k.anchor.kind == KeyAnchor::Kind::kDistance ? k.at : 0.0, k.value);
    anchors->push_back(k.anchor);
  }
  if (!uses_path_anchors(*anchors)) anchors->clear();
}

// Version 2: up to three markers at a distance, a knot or a ratio (none on a zero-length path).
std::vector<RailMarker> random_markers(Random& rng, const BakedPath& path) {
  std::vector<RailMarker> markers;
  if (!(path.length() > 0.0)) return markers;
  const int count = uniform_int(rng, 0, 3);
  for (int i = 0; i < count; ++i) {
    RailMarker m{"m" + std::to_string(i), 0.0, std::nullopt};
    const int how = uniform_int(rng, 0, 2);
    if (how == 0) m.distance = uniform(rng, 0.0, path.length());
    if (how == 1) m.key = static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(path.knots().size()) - 1));
    if (how == 2) m.ratio = uniform(rng, 0.0, 1.0);
    markers.push_back(m);
  }
  return markers;
}

}  // namespace

// PATHRAIL_TEST_DATA is the calling folder's data/ (tests/json/data), so name tests/data directly.
std::string fixture_path(const std::string& name) { return std::string(PATHRAIL_SOURCE_DIR) + "/tests/data/rails/" + name; }

std::string fixture_text(const std::string& name) {
  std::ifstream in(fixture_path(name), std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "missing fixture ", fixture_path(name));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string difference(const RailFile& a, const RailFile& b) {
  Diff d;
  if (a.paths.size() != b.paths.size()) d.note("paths", "counts differ");
  if (a.rails.size() != b.rails.size()) d.note("rails", "counts differ");
  for (std::size_t i = 0; i < a.paths.size() && i < b.paths.size(); ++i)
    compare_path(d, "paths[" + std::to_string(i) + "]", a.paths[i], b.paths[i]);
  for (std::size_t i = 0; i < a.rails.size() && i < b.rails.size(); ++i)
    compare_rail(d, "rails[" + std::to_string(i) + "]", a.rails[i], b.rails[i]);
  return d.first;
}

Failure expect_error(const std::string& text, ErrorCode code, const std::string& location,
                    const JsonReadOptions& options) {
  ImportReport report;
  const Result<RailFile> r = read_rail_json(text, options, &report);
  INFO("text: ", text.size() > 2000 ? text.substr(0, 2000) + "..." : text);
  REQUIRE_FALSE(r.ok());
  const Status s = r.status();
  INFO("status: ", s.to_string(), " (", error_code_name(s.code()), ")");
  CHECK(error_code_name(s.code()) == std::string(error_code_name(code)));
  CHECK(s.location() == location);
  CHECK_FALSE(s.message().empty());
  CHECK(report.warnings.empty());  // all-or-nothing: nothing is reported on failure
  return Failure{s};
}

Failure expect_build_error(const std::string& text, ErrorCode code, const std::string& location) {
  const RailFile file = expect_ok(text);
  const Result<RailSet> built = build_rail_set(file.paths, file.rails);
  REQUIRE_FALSE(built.ok());
  const Status s = built.status();
  INFO("status: ", s.to_string(), " (", error_code_name(s.code()), ")");
  CHECK(error_code_name(s.code()) == std::string(error_code_name(code)));
  CHECK(s.location() == location);
  CHECK_FALSE(s.message().empty());
  return Failure{s};
}

RailFile expect_ok(const std::string& text, ImportReport* report, const JsonReadOptions& options) {
  Result<RailFile> r = read_rail_json(text, options, report);
  INFO("text: ", text.size() > 2000 ? text.substr(0, 2000) + "..." : text);
  INFO("status: ", r.status().to_string());
  REQUIRE(r.ok());
  return std::move(r).value();
}

std::string document(const std::string& paths, const std::string& rails, int version) {
  return "{\"pathrail\": " + std::to_string(version) + ", \"paths\": [" + paths + "], \"rails\": [" + rails + "]}";
}

std::string line_path(const std::string& name) {
  return "{\"name\": \"" + name + "\", \"kind\": \"linear\", \"points\": [[0, 0, 0], [5, 0, 0], [10, 0, 0]]}";
}

std::string check_round_trip(const RailFile& file) {
  const Result<std::string> written = write_rail_json(file);
  INFO("write: ", written.status().to_string());
  REQUIRE(written.ok());
  const std::string& text = written.value();
  INFO("text:\n", text.size() > 4000 ? text.substr(0, 4000) + "..." : text);
  const Result<RailFile> read = read_rail_json(text);
  INFO("read: ", read.status().to_string());
  REQUIRE(read.ok());
  const std::string diff = difference(file, read.value());
  INFO("first difference: ", diff);
  CHECK(diff.empty());
  const Result<std::string> again = write_rail_json(read.value());
  REQUIRE(again.ok());
  CHECK(again.value() == text);
  return text;
}

RawRail random_rail(Random& rng, const std::string& name, const std::string& path_name, const BakedPath& path,
                    const std::string& other_rail, bool anchors) {
  RawRail r;
  r.name = name;
  r.path = path_name;
  const double length = path.length();
  const bool step = path.kind() == PathKind::kStep;
  // Follow only toward a later name, so two rails never follow each other (a cycle).
  const bool may_follow = !other_rail.empty() && name < other_rail;
  const int mode = step ? 0 : uniform_int(rng, 0, may_follow ? 5 : 4);
  r.timing.mode = static_cast<TimingMode>(mode);
  switch (r.timing.mode) {
    case TimingMode::kKeys: break;
    case TimingMode::kSpeed: r.timing.speed = uniform(rng, 0.01, 100.0); break;
    case TimingMode::kDuration: {
      r.timing.duration = uniform(rng, 0.01, 100.0);
      const char* names[] = {"linear", "smoothstep", "ease-in", "ease-out", "ease-in-out"};
      const int e = uniform_int(rng, 0, 5);
      if (e < 5) {
        REQUIRE(parse_ease_name(names[e], &r.timing.ease));
      } else {
        r.timing.ease.kind = Ease::Kind::kCubicBezier;
        r.timing.ease.bezier = {uniform(rng, 0, 1), uniform(rng, -2, 2), uniform(rng, 0, 1), uniform(rng, -2, 2)};
        r.timing.ease.name.clear();
      }
      break;
    }
    case TimingMode::kDistanceKeys: {
      const int k = uniform_int(rng, 2, 6);
      double t = uniform(rng, -3, 3), d = 0.0;
      for (int i = 0; i < k; ++i) {
        r.timing.distance_keys.emplace_back(t, d);
        t += uniform(rng, 0.01, 2.0);
        if (uniform_int(rng, 0, 4) != 0) d = std::fmin(length, d + uniform(rng, 0.0, length / k));
      }
      break;
    }
    case TimingMode::kProfile: {
      r.timing.max_speed = uniform(rng, 0.01, 100.0);
      r.timing.max_acceleration = uniform(rng, 0.01, 100.0);
      const int extra = uniform_int(rng, 0, 2);  // none, max_jerk, or max_lateral_acceleration (not both)
      if (extra == 1) {
        r.timing.has_max_jerk = true;
        r.timing.max_jerk = uniform(rng, 0.01, 1000.0);
      } else if (extra == 2) {
        r.timing.has_max_lateral_acceleration = true;
        r.timing.max_lateral_acceleration = uniform(rng, 0.01, 100.0);
      }
      break;
    }
    case TimingMode::kFollow: {
      r.timing.target_rail = other_rail;
      r.timing.smoothing_time = uniform_int(rng, 0, 4) == 0 ? 0.0 : uniform(rng, 0.0, 3.0);
      if (uniform_int(rng, 0, 1)) {
        r.timing.has_max_speed = true;
        r.timing.max_speed = uniform(rng, 0.01, 100.0);
      }
      if (uniform_int(rng, 0, 1)) {
        r.timing.has_rate = true;
        r.timing.rate = uniform(rng, 1.0, 1000.0);
      }
      if (uniform_int(rng, 0, 1)) {
        r.timing.has_window = true;
        r.timing.window = uniform_int(rng, 0, 3) == 0 ? 0.0 : uniform(rng, 0.0, 50.0);
      }
      break;
    }
  }
  // A follow timing has no start of its own (the reader ignores one).
  if (r.timing.mode != TimingMode::kFollow && uniform_int(rng, 0, 2) == 0) {
    r.timing.start = uniform(rng, -10, 10);
    r.timing.start_given = true;
  }
  r.wrap = static_cast<WrapMode>(uniform_int(rng, 0, 2));
  // A follow rail on a closed path cannot ping-pong (rail_check.cpp).
  if (r.timing.mode == TimingMode::kFollow && path.closed() && r.wrap == WrapMode::kPingPong) r.wrap = WrapMode::kLoop;
  RailOrientation& o = r.orientation;
  o.mode = static_cast<OrientationMode>(uniform_int(rng, 0, 3));
  o.forward = static_cast<ForwardAxis>(uniform_int(rng, 0, 5));
  if (o.mode != OrientationMode::kKeys && uniform_int(rng, 0, 1)) {
    o.up = random_point(rng, 1.0);
    if (o.up == glm::dvec3(0.0)) o.up = glm::dvec3(0, 0, 1);
  }
  if (o.mode == OrientationMode::kLookAt) {
    if (!other_rail.empty() && uniform_int(rng, 0, 1)) {
      o.target_rail = other_rail;
    } else {
      o.has_target = true;
      o.target = random_point(rng, 100.0);
    }
  }
  if (o.mode == OrientationMode::kKeys) {
    const std::size_t knots = path.knots().size();
    for (std::size_t i = 0; i < knots; ++i) o.rotations.push_back(random_unit_quat(rng));
    if (path.closed() && knots >= 2) o.rotations.back() = o.rotations.front();
    o.interpolation = static_cast<RotationInterpolation>(uniform_int(rng, 0, 1));
  }
  for (double d : random_distances(rng, length, uniform_int(rng, 0, 4))) r.roll.emplace_back(d, uniform(rng, -7, 7));
  for (double d : random_distances(rng, length, uniform_int(rng, 0, 3))) r.scale.emplace_back(d, random_point(rng, 3.0));
  if (uniform_int(rng, 0, 1)) {
    r.has_camera = true;
    r.camera.yfov = uniform(rng, 0.1, 3.0);
    r.camera.znear = uniform(rng, 0.001, 1.0);
    r.camera.zfar = r.camera.znear + uniform(rng, 1.0, 1e5);
    for (double d : random_distances(rng, length, uniform_int(rng, 0, 3))) r.camera.yfov_keys.emplace_back(d, uniform(rng, 0.1, 3.0));
  }
  if (anchors) {
    anchor_some(rng, path, &r.roll, &r.roll_anchors);
    anchor_some(rng, path, &r.scale, &r.scale_anchors);
    anchor_some(rng, path, &r.camera.yfov_keys, &r.camera.yfov_anchors);
    r.markers = random_markers(rng, path);
  }
  return r;
}

}  // namespace pathrail_test
