// The layout for edits against the results of the layout before it (frames recorded in
// tests/data/before_edits by the tool built before the change): positions within 1e-12 of the
// path's scale, rotations within 1e-12 rad.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pathrail/json.hpp"
#include "pathrail/rail/rail_builder.hpp"

using namespace pathrail;

namespace {

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("sampled frames stay within 1e-12 of the layout before live edits") {
  const std::string dir = std::string(PATHRAIL_TEST_DATA) + "/before_edits/";
  std::ifstream cases(dir + "cases.txt");
  std::string name;
  int files = 0;
  double worst_position = 0.0, worst_angle = 0.0;
  while (std::getline(cases, name)) {
    if (name.empty()) continue;
    ++files;
    Result<RailFile> file = read_rail_file(dir + name);
    REQUIRE(file);
    Result<RailSet> set = build_rail_set(file->paths, file->rails);
    REQUIRE(set);
    double scale = 1.0;
    for (const glm::dvec3& p : file->paths[0].points) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    for (const char* rail : {"rmf", "look"}) {
      const std::string stem = name.substr(0, name.size() - 5);
      const std::vector<std::vector<double>> rows = read_csv(dir + stem + "." + rail + ".csv");
      REQUIRE(rows.size() > 10);
      const int index = set->find(rail);
      REQUIRE(index >= 0);
      for (const std::vector<double>& row : rows) {
        const RailSample s = set->sample(static_cast<std::size_t>(index), row[1], nullptr, SampleFields::kVelocities);
        const glm::dvec3 p = s.transform.position;
        const double dp = std::max({std::fabs(p.x - row[3]), std::fabs(p.y - row[4]), std::fabs(p.z - row[5])});
        const glm::dquat& q = s.transform.rotation;
        // The angle between two unit quaternions, well conditioned near 0: 4 asin(|q - s r| / 2),
        // s the sign that makes them the same rotation (acos of the dot product loses half the digits).
        const double sign = q.x * row[6] + q.y * row[7] + q.z * row[8] + q.w * row[9] < 0.0 ? -1.0 : 1.0;
        const double dx = q.x - sign * row[6], dy = q.y - sign * row[7], dz = q.z - sign * row[8], dw = q.w - sign * row[9];
        const double angle = 4.0 * std::asin(std::min(1.0, 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz + dw * dw)));
        worst_position = std::max(worst_position, dp / scale);
        worst_angle = std::max(worst_angle, angle);
        INFO(name, " rail ", std::string(rail), " time ", row[1]);
        CHECK(dp <= 1e-12 * scale);
        CHECK(angle <= 1e-12);
      }
    }
  }
  MESSAGE(files, " files; worst position change ", worst_position, " of scale, rotation ", worst_angle, " rad");
  CHECK(files == 14);
}
