// DCC-safe glTF export: an importer that drops CUBICSPLINE tangents and draws its own auto-clamped
// Bézier handles through the key values (Blender 3.x's F-curves), emulated here from Blender's
// rule, still lands on the rail within 1e-4 of the path's bounding-box diagonal between keys.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "pathrail/gltf.hpp"
#include "pathrail/json.hpp"
#include "rail_size.hpp"
#include "test_helpers.hpp"

using namespace pathrail;
using namespace pathrail_test;

namespace {

// One F-curve key as Blender stores it: the key and its two handles, as (time, value) points.
struct BezTriple {
  std::array<double, 2> left, key, right;
};

// Blender's auto-clamped handles (BKE_nurb_handle_calc for F-curves): with p1, p3 the neighbours
// (mirrored at an end), tvec = (p3 - p2) / dx_b + (p2 - p1) / dx_a, len = tvec.x * 2.5614, handles
// p2 -+ tvec * dx / len; clamped: flat at an extremum, a handle beyond a neighbour's value pulled
// back to it (and the other aligned); the first and last keys flat (constant extrapolation).
std::vector<BezTriple> blender_auto_clamped(const std::vector<double>& times, const std::vector<double>& values) {
  const std::size_t n = times.size();
  std::vector<BezTriple> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::array<double, 2> p2{times[k], values[k]};
    std::array<double, 2> p1 = k > 0 ? std::array<double, 2>{times[k - 1], values[k - 1]} : std::array<double, 2>{};
    std::array<double, 2> p3 = k + 1 < n ? std::array<double, 2>{times[k + 1], values[k + 1]} : std::array<double, 2>{};
    if (k == 0) p1 = {2 * p2[0] - p3[0], 2 * p2[1] - p3[1]};
    if (k + 1 == n) p3 = {2 * p2[0] - p1[0], 2 * p2[1] - p1[1]};
    const double dxa = p2[0] - p1[0], dxb = p3[0] - p2[0];
    const double tvec_x = (p3[0] - p2[0]) / dxb + (p2[0] - p1[0]) / dxa;
    const double tvec_y = (p3[1] - p2[1]) / dxb + (p2[1] - p1[1]) / dxa;
    const double len = tvec_x * 2.5614;
    BezTriple b;
    b.key = p2;
    b.left = {p2[0] - tvec_x * dxa / len, p2[1] - tvec_y * dxa / len};
    b.right = {p2[0] + tvec_x * dxb / len, p2[1] + tvec_y * dxb / len};
    if (k == 0 || k + 1 == n) {
      b.left[1] = b.right[1] = p2[1];
    } else {
      const double ydiff1 = p1[1] - p2[1], ydiff2 = p3[1] - p2[1];
      if ((ydiff1 <= 0 && ydiff2 <= 0) || (ydiff1 >= 0 && ydiff2 >= 0)) {
        b.left[1] = b.right[1] = p2[1];
      } else {
        bool left_violates = false, right_violates = false;
        if ((ydiff1 <= 0 && p1[1] > b.left[1]) || (ydiff1 > 0 && p1[1] < b.left[1])) b.left[1] = p1[1], left_violates = true;
        if ((ydiff2 <= 0 && p3[1] > b.right[1]) || (ydiff2 > 0 && p3[1] < b.right[1])) b.right[1] = p3[1], right_violates = true;
        // Keep the handles in line with the key: the one that did not violate turns to follow.
        if (left_violates && !right_violates)
          b.right[1] = p2[1] - (b.left[1] - p2[1]) * (b.right[0] - p2[0]) / (p2[0] - b.left[0]);
        if (right_violates && !left_violates)
          b.left[1] = p2[1] - (b.right[1] - p2[1]) * (p2[0] - b.left[0]) / (b.right[0] - p2[0]);
      }
    }
    out[k] = b;
  }
  return out;
}

// The F-curve's value at `time` between keys a and b: the Bézier a.key, a.right, b.left, b.key,
// its time solved by Newton with bisection.
double fcurve_value(const BezTriple& a, const BezTriple& b, double time) {
  auto bez = [](double p0, double p1, double p2, double p3, double s) {
    const double r = 1 - s;
    return r * r * r * p0 + 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s * p3;
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 80; ++i) {
    const double s = 0.5 * (lo + hi);
    if (bez(a.key[0], a.right[0], b.left[0], b.key[0], s) < time) lo = s;
    else hi = s;
  }
  return bez(a.key[1], a.right[1], b.left[1], b.key[1], 0.5 * (lo + hi));
}

// The largest miss (relative to the diagonal) between keys of the emulated importer on every
// rail of the set's export.
double tangent_dropping_error(const RailSet& set, double fps, bool dcc_safe) {
  GltfExportOptions options;
  options.fps = fps;
  options.dcc_safe = dcc_safe;
  Result<std::string> bytes = export_gltf(set, options);
  INFO(bytes.status().to_string());
  REQUIRE(bytes.ok());
  Result<GltfDocument> doc = read_gltf_memory(bytes.value(), "");
  REQUIRE(doc.ok());
  const GltfAnimation& anim = doc->animations[0];
  double worst = 0.0;
  for (std::size_t r = 0; r < set.rails().size(); ++r) {
    const GltfSampler* translation = nullptr;
    for (const GltfChannel& ch : anim.channels)
      if (ch.node == static_cast<int>(r) && ch.path == GltfTargetPath::kTranslation) translation = &anim.samplers[ch.sampler];
    REQUIRE(translation != nullptr);
    const std::size_t n = translation->key_count();
    if (n < 2) continue;
    std::array<std::vector<BezTriple>, 3> curves;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> values;
      for (std::size_t k = 0; k < n; ++k) values.push_back(translation->value(k)[c]);  // the tangents dropped
      curves[c] = blender_auto_clamped(translation->times, values);
    }
    const BakedRail& rail = set.rails()[r];
    const double diag = rail_path_diagonal(rail);
    const double end = rail.start_time() + rail.duration();
    for (std::size_t k = 0; k + 1 < n; ++k) {
      for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        const double t = translation->times[k] + f * (translation->times[k + 1] - translation->times[k]);
        glm::dvec3 drawn;
        for (int c = 0; c < 3; ++c) drawn[c] = fcurve_value(curves[c][k], curves[c][k + 1], t);
        const double at = rail.wrap() != WrapMode::kClamp && t >= end ? std::nextafter(end, 0.0) : t;
        worst = std::max(worst, glm::length(drawn - set.sample(r, at).transform.position) / diag);
      }
    }
  }
  return worst;
}

RailSet rails_from_file(const std::string& name) {
  Result<RailFile> file = read_rail_file(std::string(PATHRAIL_SOURCE_DIR) + "/samples/data/" + name);
  REQUIRE(file.ok());
  Result<RailSet> set = build_rail_set(file->paths, file->rails);
  REQUIRE(set.ok());
  return std::move(set).value();
}

}  // namespace

TEST_CASE("DCC-safe export: an importer that drops the tangents (Blender's auto-clamped handles) stays within 1e-4") {
  std::vector<RailSet> sets;
  sets.push_back(rails_from_file("camera_rail.json"));
  sets.push_back(rails_from_file("follow_rail.json"));
  // Random Catmull-Rom rails, keys and speed timing, unequal spacing.
  for (int seed = 0; seed < property_count(6); ++seed) {
    Random rng(static_cast<std::uint64_t>(seed) + 4400);
    RawPath path;
    path.name = "p";
    path.kind = PathKind::kCatmullRom;
    glm::dvec3 p(0.0);
    double t = 0.0;
    for (int i = 0, n = uniform_int(rng, 4, 8); i < n; ++i) {
      path.points.push_back(p);
      p += glm::dvec3(uniform(rng, 2, 12), uniform(rng, -4, 4), uniform(rng, -6, 6));
      if (seed % 2 == 0) path.times.push_back(t);
      t += uniform(rng, 0.5, 2.0);
    }
    RawRail rail;
    rail.name = "r";
    rail.path = "p";
    rail.timing.mode = seed % 2 == 0 ? TimingMode::kKeys : TimingMode::kSpeed;
    rail.timing.speed = uniform(rng, 3, 10);
    Result<RailSet> set = build_rail_set({path}, {rail});
    REQUIRE(set.ok());
    sets.push_back(std::move(set).value());
  }
  double worst_safe = 0.0, worst_default = 0.0;
  for (double fps : {24.0, 30.0, 60.0}) {
    for (std::size_t i = 0; i < sets.size(); ++i) {
      INFO("set ", i, " fps ", fps);
      const double safe = tangent_dropping_error(sets[i], fps, true);
      CHECK(safe <= 1e-4);
      worst_safe = std::max(worst_safe, safe);
      worst_default = std::max(worst_default, tangent_dropping_error(sets[i], fps, false));
    }
  }
  MESSAGE("tangent-dropping importer, worst miss between keys / diagonal: DCC-safe keys ", worst_safe,
          ", default keys ", worst_default);
  // The default keys (few, exact tangents) are not enough for such an importer: what the mode is for.
  CHECK(worst_default > 1e-4);
}
