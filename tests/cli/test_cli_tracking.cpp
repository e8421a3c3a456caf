// Tracking on the command line and in the rail file : `markers` read, validated and
// written back; `inspect` listing them; `sample --crossings` against the runtime's own per-frame
// query and against closed-form crossing times; `eval --nearest` against project() computed here
// and a brute-force scan of the path.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/json.hpp"
#include "pathrail/motion/nearest_point.hpp"
#include "pathrail/path/path_builder.hpp"
#include "random_paths.hpp"
#include "test_helpers.hpp"

using namespace pathrail;

namespace {

// A closed square-ish loop (L about 16.8) and an open polyline whose knots are at 0, 3, 7, 19.
const char* kTrackingFile = R"({"pathrail": 1, "paths": [
  {"name": "loop", "kind": "catmull-rom", "closed": true, "points": [[0, 0, 0], [4, 0, 0], [4, 0, 4], [0, 0, 4]]},
  {"name": "line", "kind": "linear", "points": [[0, 0, 0], [3, 0, 0], [3, 4, 0], [3, 4, 12]]}],
 "rails": [
  {"name": "lap", "path": "loop", "timing": {"mode": "speed", "speed": 10, "start": 0.25}, "wrap": "loop",
   "markers": [{"name": "gate", "distance": 3.5}, {"name": "k2", "key": 2}, {"name": "seam", "distance": 0}]},
  {"name": "shuttle", "path": "line", "timing": {"mode": "duration", "duration": 2, "ease": "smoothstep"},
   "wrap": "ping-pong",
   "markers": [{"name": "home", "distance": 0}, {"name": "k1", "key": 1}, {"name": "mid", "distance": 9.5},
               {"name": "far", "key": 3}]}]})";

// Shortest round-trip text, as the CLI prints numbers.
std::string shortest(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text, std::string* header) {
  std::vector<std::vector<std::string>> rows;
  std::size_t start = 0;
  bool first = true;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    if (first) {
      *header = line;
      first = false;
      continue;
    }
    std::vector<std::string> cells;
    std::size_t c = 0;
    while (true) {
      const std::size_t comma = line.find(',', c);
      cells.push_back(line.substr(c, comma == std::string::npos ? std::string::npos : comma - c));
      if (comma == std::string::npos) break;
      c = comma + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

RailSet build_set(const RailFile& file) {
  Result<RailSet> set = build_rail_set(file.paths, file.rails);
  REQUIRE(set.ok());
  return std::move(set).value();
}

RailFile read(const std::string& text, ImportReport* report = nullptr) {
  Result<RailFile> file = read_rail_json(text, {}, report);
  REQUIRE(file.ok());
  return std::move(file).value();
}

Status read_error(const std::string& markers_json) {
  const std::string text = std::string(R"({"pathrail": 1, "paths": [{"name": "line", "kind": "linear",
    "points": [[0, 0, 0], [3, 0, 0], [3, 4, 0]]}], "rails": [{"name": "r", "path": "line", "markers": )") +
                           markers_json + "}]}";
  // What needs the path's length (a distance beyond L) is refused when the rails are built.
  Result<RailFile> file = read_rail_json(text);
  if (file.ok()) {
    const Result<RailSet> built = build_rail_set(file->paths, file->rails);
    REQUIRE_FALSE(built.ok());
    return built.status();
  }
  return file.status();
}

}  // namespace

TEST_SUITE("CliTracking") {
  TEST_CASE("rail-file markers are read, checked with their JSON pointer, and written back with keys kept") {
    const RailFile file = read(kTrackingFile);
    REQUIRE(file.rails.size() == 2);
    const std::vector<RailMarker>& m = file.rails[0].markers;
    REQUIRE(m.size() == 3);
    CHECK(m[0].name == "gate");
    CHECK(m[0].distance == 3.5);
    CHECK_FALSE(m[0].key.has_value());
    REQUIRE(m[1].key.has_value());
    CHECK(*m[1].key == 2);

    Result<std::string> text = write_rail_json(file);
    REQUIRE(text.ok());
    CHECK(text->find("\"key\": 2") != std::string::npos);  // a knot marker stays a knot marker
    const RailFile again = read(text.value());
    for (std::size_t r = 0; r < file.rails.size(); ++r) {
      REQUIRE(again.rails[r].markers.size() == file.rails[r].markers.size());
      for (std::size_t i = 0; i < file.rails[r].markers.size(); ++i) {
        CHECK(again.rails[r].markers[i].name == file.rails[r].markers[i].name);
        CHECK(again.rails[r].markers[i].key == file.rails[r].markers[i].key);
        CHECK(again.rails[r].markers[i].distance == file.rails[r].markers[i].distance);
      }
    }

    Status s = read_error(R"([{"name": "a", "distance": 1}, {"name": "b", "distance": 1, "key": 1}])");
    CHECK(s.code() == ErrorCode::kUnsupported);
    CHECK(s.location() == "/rails/0/markers/1/key");
    s = read_error(R"([{"name": "a", "distance": 1}, {"name": "b"}])");
    CHECK(s.code() == ErrorCode::kMissingField);
    CHECK(s.location() == "/rails/0/markers/1/distance");
    s = read_error(R"([{"distance": 1}])");
    CHECK(s.location() == "/rails/0/markers/0/name");
    s = read_error(R"([{"name": "a", "key": 1.5}])");
    CHECK(s.code() == ErrorCode::kWrongType);
    CHECK(s.location() == "/rails/0/markers/0/key");
    CHECK(read_error(R"([{"name": "a", "key": -1}])").code() == ErrorCode::kWrongType);
    s = read_error(R"([{"name": "a", "key": 0}, {"name": "b", "key": 1}, {"name": "c", "key": 2}, {"name": "d", "key": 3}])");
    CHECK(s.code() == ErrorCode::kOutOfRange);  // knots 0 .. 2
    CHECK(s.location() == "/rails/0/markers/3/key");
    s = read_error(R"([{"name": "a", "distance": 7.5}])");  // L = 7
    CHECK(s.code() == ErrorCode::kOutOfRange);
    CHECK(s.location() == "/rails/0/markers/0/distance");
    CHECK(read_error(R"([{"name": "a", "distance": -1}])").location() == "/rails/0/markers/0/distance");
    CHECK(read_error(R"({"name": "a"})").code() == ErrorCode::kWrongType);

    ImportReport report;
    const std::string extra = std::string(kTrackingFile).replace(std::string(kTrackingFile).find("\"name\": \"gate\","),
                                                                 15, "\"name\": \"gate\", \"colour\": 1,");
    read(extra, &report);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "/rails/0/markers/0/colour: unknown field");
  }

  TEST_CASE("inspect lists each rail's markers: name, key when given, distance along the path") {
    const std::string path = write_temp_file("tracking_inspect.json", kTrackingFile);
    const RailFile file = read(kTrackingFile);
    const RailSet set = build_set(file);
    const double k2 = set.rails()[0].path().cumulative_lengths()[2];
    const CliResult text = run_cli("inspect '" + path + "'");
    REQUIRE(text.exit_code == 0);
    CHECK(text.out.find("  marker 0 \"gate\": distance 3.5\n") != std::string::npos);
    CHECK(text.out.find("  marker 1 \"k2\": key 2, distance " + shortest(k2) + "\n") != std::string::npos);
    CHECK(text.out.find("  marker 3 \"far\": key 3, distance 19\n") != std::string::npos);

    const CliResult json = run_cli("inspect '" + path + "' --json");
    REQUIRE(json.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(json.out);
    const nlohmann::json& markers = j["rails"][0]["markers"];
    REQUIRE(markers.size() == 3);
    CHECK(markers[0]["name"] == "gate");
    CHECK(markers[0]["distance"].get<double>() == 3.5);
    CHECK_FALSE(markers[0].contains("key"));
    CHECK(markers[1]["key"] == 2);
    CHECK(markers[1]["distance"].get<double>() == k2);
    CHECK(j["rails"][1]["markers"][1]["distance"].get<double>() == 3.0);
  }

  TEST_CASE("sample --crossings gives the runtime's per-frame crossings and the closed-form times") {
    const std::string path = write_temp_file("tracking_sample.json", kTrackingFile);
    const RailFile file = read(kTrackingFile);
    const RailSet set = build_set(file);
    for (const char* rail_name : {"lap", "shuttle"}) {
      for (const double fps : {7.0, 60.0, 0.9}) {
        const std::string args = "sample '" + path + "' --rail " + rail_name + " --crossings --fps " + shortest(fps) +
                                 " --duration 9.3";
        const CliResult r = run_cli(args);
        REQUIRE(r.exit_code == 0);
        std::string header;
        const auto rows = csv_rows(r.out, &header);
        CHECK(header == "frame,time,marker,name,direction,distance");

        // The runtime's per-frame query, frame k reporting the crossings since frame k-1.
        const int index = set.find(rail_name);
        const BakedRail& rail = set.rails()[static_cast<std::size_t>(index)];
        const RawRail& raw = file.rails[static_cast<std::size_t>(index)];
        const double start = rail.start_time();
        const long long frames = static_cast<long long>(std::floor(9.3 * fps + 1e-9)) + 1;
        std::vector<std::vector<std::string>> expected;
        for (long long k = 1; k < frames; ++k) {
          const double kd = static_cast<double>(k);
          MarkerCrossing out[32];
          const CrossingQuery q = rail.crossed(start + (kd - 1.0) / fps, start + kd / fps, out, 32);
          REQUIRE(q.complete);
          for (std::size_t i = 0; i < q.count; ++i) {
            const RailMarker& m = raw.markers[out[i].marker];
            const double d = m.key ? rail.path().cumulative_lengths()[*m.key] : m.distance;
            expected.push_back({std::to_string(k), shortest(start + kd / fps), std::to_string(out[i].marker), m.name,
                                std::to_string(out[i].direction), shortest(d)});
          }
        }
        INFO(args);
        CHECK(rows == expected);
        CHECK(!rows.empty());

        // Closed form: each crossing's frame is the first whose time reaches the event time.
        const double L = rail.path().length();
        for (const auto& row : rows) {
          const std::size_t marker = static_cast<std::size_t>(std::stoul(row[2]));
          const double m = number(row[5]);
          const double t = number(row[1]);
          if (std::string(rail_name) == "lap") {
            // Speed 10 from 0.25: at the seam (0) when a lap ends, else at m + kL.
            const double o = m == 0.0 ? L : m;
            const double laps = std::floor((10.0 * (t - start) - o) / L + 1e-9);  // the last one by t
            const double event = start + (laps * L + o) / 10.0;
            CHECK(event > t - 1.0 / fps);
            CHECK(event <= t + 1e-12);
            CHECK(row[4] == "1");
          } else {
            // Smoothstep over 2 s there and back: at distance m where 3x^2 - 2x^3 = m / L.
            double lo = 0.0, hi = 1.0;
            for (int i = 0; i < 200; ++i) {
              const double x = 0.5 * (lo + hi);
              ((3.0 * x * x - 2.0 * x * x * x) * L < m ? lo : hi) = x;
            }
            const double x = 0.5 * (lo + hi);
            const double phase = std::fmod(t - start, 4.0);
            const bool forward = row[4] == "1";
            const double event = forward ? x * 2.0 : 4.0 - x * 2.0;
            // The event happened within the last frame (modulo the 4 s period).
            double lag = phase - event;
            if (lag < -1e-9) lag += 4.0;
            CHECK(lag >= -1e-9);
            CHECK(lag < 1.0 / fps + 1e-9);
            if (marker == 0) CHECK_FALSE(forward);  // home fires on arrival only, never when leaving
            if (marker == 3) CHECK(forward);        // the far end likewise
          }
        }
      }
    }
    // Frame 0 reports nothing: the rail starts at "home" without arriving there.
    const CliResult first = run_cli("sample '" + path + "' --rail shuttle --crossings --frames 1");
    CHECK(first.out == "frame,time,marker,name,direction,distance\n");

    const CliResult json = run_cli("sample '" + path + "' --rail lap --crossings --fps 7 --duration 2 --format json");
    REQUIRE(json.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(json.out);
    CHECK(j["columns"] == nlohmann::json({"frame", "time", "marker", "name", "direction", "distance"}));
    const CliResult csv = run_cli("sample '" + path + "' --rail lap --crossings --fps 7 --duration 2");
    std::string header;
    const auto rows = csv_rows(csv.out, &header);
    REQUIRE(j["rows"].size() == rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      CHECK(j["rows"][i][3] == rows[i][3]);
      CHECK(j["rows"][i][1].get<double>() == number(rows[i][1]));
    }

    // CSV has no quoting (docs/cli.md), so a marker name with a comma or a quote is bad input.
    const std::string odd = write_temp_file("tracking_odd_names.json", R"({"pathrail": 1, "paths": [
      {"name": "line", "kind": "linear", "points": [[0, 0, 0], [10, 0, 0]]}], "rails": [
      {"name": "r", "path": "line", "timing": {"mode": "speed", "speed": 1},
       "markers": [{"name": "a-b", "distance": 2}, {"name": "say \"hi\"", "distance": 4}]}]})");
    const CliResult quoted = run_cli("sample '" + odd + "' --crossings --fps 1");
    CHECK(quoted.exit_code == 1);
    CHECK(quoted.err.find("/rails/0/markers/1/name") != std::string::npos);

    CHECK(run_cli("sample '" + path + "' --rail lap --crossings --velocity").exit_code == 2);
    CHECK(run_cli("sample x.glb --crossings").exit_code == 2);
    const CliResult help = run_cli("sample --help");
    CHECK(help.out.find("--crossings") != std::string::npos);
  }

  TEST_CASE("markers by ratio and by knot: inspect names the anchor, crossings report the placed distance") {
    // A 10-unit line with knots at 0, 4, 10: knot 1 is at 4, ratio 0.25 at 2.5.
    const std::string path = write_temp_file("tracking_anchored_markers.json", R"({"pathrail": 2, "paths": [
      {"name": "line", "kind": "linear", "points": [[0, 0, 0], [4, 0, 0], [10, 0, 0]]}], "rails": [
      {"name": "r", "path": "line", "timing": {"mode": "speed", "speed": 1},
       "markers": [{"name": "quarter", "ratio": 0.25}, {"name": "knot", "key": 1}]}]})");
    const CliResult inspect = run_cli("inspect '" + path + "'");
    REQUIRE(inspect.exit_code == 0);
    CHECK(inspect.out.find("marker 0 \"quarter\": ratio 0.25, distance 2.5") != std::string::npos);
    CHECK(inspect.out.find("marker 1 \"knot\": key 1, distance ") != std::string::npos);  // 4 (as integrated)
    const CliResult json = run_cli("inspect '" + path + "' --json");
    REQUIRE(json.exit_code == 0);
    const nlohmann::json markers = nlohmann::json::parse(json.out)["rails"][0]["markers"];
    CHECK(markers[0]["ratio"] == 0.25);
    CHECK(markers[0]["distance"] == 2.5);
    CHECK(markers[1]["key"] == 1);
    CHECK(std::fabs(markers[1]["distance"].get<double>() - 4.0) <= 1e-12);
    const CliResult crossings = run_cli("sample '" + path + "' --crossings --fps 1");
    REQUIRE(crossings.exit_code == 0);
    std::string header;
    const auto rows = csv_rows(crossings.out, &header);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0][3] == "quarter");
    CHECK(number(rows[0][5]) == 2.5);
    CHECK(number(rows[0][1]) == 3.0);  // the first frame at or after 2.5 s
    CHECK(rows[1][3] == "knot");
    CHECK(std::fabs(number(rows[1][5]) - 4.0) <= 1e-12);
  }

  TEST_CASE("eval --nearest gives the global closest point, checked against project() and brute force") {
    // A circle of radius 5 (8 points, closed centripetal Catmull-Rom) and a hairpin.
    std::string circle = R"({"pathrail": 1, "paths": [{"name": "circle", "kind": "catmull-rom", "closed": true, "points": [)";
    for (int i = 0; i < 8; ++i) {
      const double a = i * 3.14159265358979323846 / 4.0;
      circle += (i ? ", [" : "[") + shortest(5.0 * std::cos(a)) + ", " + shortest(5.0 * std::sin(a)) + ", 0]";
    }
    circle += "]}]}";
    const std::string path = write_temp_file("tracking_nearest.json", circle);
    const RailFile file = read(circle);
    Result<BakedPath> baked = build_path(file.paths[0]);
    REQUIRE(baked.ok());

    pathrail_test::Random rng(99);
    std::vector<glm::dvec3> points = {{0, 0, 0}, {7, 1, 0.5}, {-2, 3, -1}};
    for (int i = 0; i < 20; ++i) points.push_back(pathrail_test::random_point(rng, 9.0));
    std::string list;
    for (const glm::dvec3& p : points)
      list += (list.empty() ? "" : ",") + shortest(p.x) + "," + shortest(p.y) + "," + shortest(p.z);
    const CliResult r = run_cli("eval '" + path + "' --nearest " + list);
    REQUIRE(r.exit_code == 0);
    std::string header;
    const auto rows = csv_rows(r.out, &header);
    CHECK(header == "qx,qy,qz,distance,segment,u,px,py,pz,separation,ambiguous,minima");
    REQUIRE(rows.size() == points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      INFO("point ", i);
      const Projection p = project(baked.value(), points[i]);
      CHECK(number(rows[i][3]) == p.distance);
      CHECK(number(rows[i][4]) == static_cast<double>(p.location.segment));
      CHECK(number(rows[i][5]) == p.location.u);
      CHECK(number(rows[i][6]) == p.point.x);
      CHECK(number(rows[i][7]) == p.point.y);
      CHECK(number(rows[i][8]) == p.point.z);
      const double separation = number(rows[i][9]);
      CHECK(separation == std::sqrt(p.squared_distance));
      // Brute force: no sample of the path is closer, and the reported point is on the path.
      double best = INFINITY;
      for (std::size_t s = 0; s < baked->segment_count(); ++s)
        for (int k = 0; k <= 4000; ++k)
          best = std::fmin(best, glm::length(baked->position(SegmentLocation{s, k / 4000.0}) - points[i]));
      CHECK(separation <= best + 1e-12);
      CHECK(separation >= best - 1e-4);  // the scan's spacing bounds how far above the minimum it is
      CHECK_VEC3_NEAR(baked->position(p.location), p.point, 1e-12);
      CHECK(number(rows[i][10]) == (i == 0 ? 1.0 : 0.0));  // only the center is ambiguous
    }
    CHECK(number(rows[0][11]) > 1.0);

    const CliResult json = run_cli("eval '" + path + "' --nearest 7,1,0.5 --format json");
    REQUIRE(json.exit_code == 0);
    CHECK(nlohmann::json::parse(json.out)["rows"][0][3].get<double>() == number(rows[1][3]));

    CHECK(run_cli("eval '" + path + "' --nearest 1,2").exit_code == 2);        // not whole points
    CHECK(run_cli("eval '" + path + "' --nearest 1,2,x").exit_code == 2);      // not a number
    CHECK(run_cli("eval '" + path + "' --nearest 1,2,3 --derivatives").exit_code == 2);
    CHECK(run_cli("eval '" + path + "' --distance 1 --ambiguity 0.1").exit_code == 2);
    CHECK(run_cli("eval '" + path + "' --nearest 1,2,3 --ambiguity -1").exit_code == 2);
    CHECK(run_cli("eval '" + path + "' --nearest 1,2,3 --param 1").exit_code == 2);
    const CliResult nan = run_cli("eval '" + path + "' --nearest 1,nan,3");
    CHECK(nan.exit_code == 1);  // like eval's other lists: a number that is no point is bad input
    CHECK(nan.err.find(path + ": --nearest point 0: not finite") == 0);
    CHECK(run_cli("eval --help").out.find("--nearest") != std::string::npos);
  }
}
