// SVG pictures: well-formed XML with the SVG 1.1 root, the path data are exact cubic Bézier
// commands that re-evaluate to the curve, every layer and view plane, step paths, escaping, and the
// rail layers (frames as small axes, a speed heat-map).
#include <cmath>
#include <sstream>
#include <vector>

#include "drawing_helpers.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/path/path_builder.hpp"
#include "pathrail/tools/svg.hpp"
#include "xml_check.hpp"

using namespace pathrail;
using pathrail_test::Random;

namespace {
BakedPath bake(const RawPath& raw) {
  Result<BakedPath> built = build_path(raw);
  REQUIRE(built.ok());
  return std::move(built).value();
}

struct Cubic {
  double x[4], y[4];
};

// Parses "M x y C x1 y1 x2 y2 x3 y3 ... [Z]" into cubic pieces.
std::vector<Cubic> parse_path_data(const std::string& d, bool* closed) {
  std::istringstream in(d);
  std::string token;
  std::vector<Cubic> out;
  double cx = 0, cy = 0;
  *closed = false;
  while (in >> token) {
    if (token == "M") {
      in >> cx >> cy;
    } else if (token == "C") {
      Cubic c;
      c.x[0] = cx;
      c.y[0] = cy;
      for (int k = 1; k < 4; ++k) in >> c.x[k] >> c.y[k];
      cx = c.x[3];
      cy = c.y[3];
      out.push_back(c);
    } else if (token == "Z") {
      *closed = true;
    } else {
      FAIL("unexpected token in path data: ", token);
    }
  }
  return out;
}

double cubic_at(const double* v, double u) {
  const double w = 1 - u;
  return w * w * w * v[0] + 3 * w * w * u * v[1] + 3 * w * u * u * v[2] + u * u * u * v[3];
}

const XmlElement* find_curve(const XmlCheck& xml, std::size_t index) {
  std::size_t seen = 0;
  for (const XmlElement& e : xml.elements) {
    auto c = e.attributes.find("class");
    if (e.name == "path" && c != e.attributes.end() && c->second == "curve" && seen++ == index) return &e;
  }
  return nullptr;
}
}  // namespace

TEST_SUITE("Svg") {
  TEST_CASE("the svg is well-formed XML and its C commands re-evaluate to the curve, in every plane") {
    Random rng(6008);
    const int count = pathrail_test::property_count(10);
    for (int trial = 0; trial < count; ++trial) {
      for (PathKind kind : {PathKind::kCatmullRom, PathKind::kHermite, PathKind::kBezier, PathKind::kBSpline, PathKind::kLinear}) {
        const RawPath raw = pathrail_test::random_raw_path(rng, kind, 3, 6);
        const BakedPath path = bake(raw);
        for (SvgPlane plane : {SvgPlane::kXY, SvgPlane::kXZ, SvgPlane::kYZ}) {
          SvgOptions o;
          o.plane = plane;
          o.layers = {true, true, true, true, true, true};
          SvgPath sp;
          sp.path = &path;
          sp.control_polygon = raw.points;
          Result<std::string> svg = write_svg({sp}, o);
          REQUIRE(svg.ok());
          const XmlCheck xml = check_xml(svg.value());
          INFO(xml.error);
          REQUIRE(xml.ok);
          REQUIRE(xml.elements[0].name == "svg");
          CHECK(xml.elements[0].attributes.at("xmlns") == "http://www.w3.org/2000/svg");
          CHECK(xml.elements[0].attributes.at("version") == "1.1");
          CHECK(xml.elements[0].attributes.count("viewBox") == 1);
          const XmlElement* curve = find_curve(xml, 0);
          REQUIRE(curve != nullptr);
          bool closed = false;
          const std::vector<Cubic> cubics = parse_path_data(curve->attributes.at("d"), &closed);
          REQUIRE(cubics.size() == path.segment_count());
          CHECK(closed == path.closed());
          for (std::size_t i = 0; i < cubics.size(); ++i)
            for (double u = 0.0; u <= 1.0; u += 0.125) {
              const glm::dvec3 p = path.position({i, u});
              const double want_x = plane == SvgPlane::kYZ ? p.y : p.x;
              const double want_y = plane == SvgPlane::kXY ? p.y : p.z;
              const double scale = 1.0 + std::fabs(want_x) + std::fabs(want_y);
              CHECK(std::fabs(cubic_at(cubics[i].x, u) - want_x) <= 1e-12 * scale);
              CHECK(std::fabs(cubic_at(cubics[i].y, u) - want_y) <= 1e-12 * scale);
            }
          // The curves are drawn in a group flipped so +up is up.
          bool flipped = false;
          for (const XmlElement& e : xml.elements)
            if (e.name == "g" && e.attributes.count("transform") && e.attributes.at("transform") == "scale(1,-1)") flipped = true;
          CHECK(flipped);
        }
      }
    }
  }

  TEST_CASE("layers: knots by continuity class, the flattened vertex count, a legend, escaped names") {
    RawPath raw;
    raw.name = "a <b> & \"c\"";
    raw.kind = PathKind::kLinear;
    raw.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    const BakedPath corner = bake(raw);
    RawPath smooth;
    smooth.name = "s";
    smooth.kind = PathKind::kBSpline;
    smooth.points = {{0, 0, 0}, {2, 1, 0}, {4, 0, 0}, {6, 1, 0}};
    const BakedPath spline = bake(smooth);
    SvgOptions o;
    o.layers = {false, true, false, true, false, true};
    o.flatten_tolerance = 0.01;
    const std::string svg = write_svg({{&corner, {}}, {&spline, {}}}, o).value();
    const XmlCheck xml = check_xml(svg);
    INFO(xml.error);
    REQUIRE(xml.ok);
    int corners = 0, c2 = 0, ends = 0;
    bool legend_count = false, name_ok = false;
    for (const XmlElement& e : xml.elements) {
      auto c = e.attributes.find("class");
      if (c != e.attributes.end()) {
        corners += c->second == "knot-corner";
        c2 += c->second == "knot-c2";
        ends += c->second == "knot-end";
      }
      if (e.name == "text" && e.text.find("flattened 's' (tolerance 0.01): ") != std::string::npos) legend_count = true;
      if (e.name == "text" && e.text == raw.name) name_ok = true;
    }
    CHECK(corners == 1);  // the linear path's one interior knot
    CHECK(c2 == 2);       // the B-spline's two interior knots
    CHECK(ends == 4);
    CHECK(legend_count);
    CHECK(name_ok);
    CHECK(svg.find("a &lt;b&gt; &amp; &quot;c&quot;") != std::string::npos);
  }

  TEST_CASE("step paths are drawn as held values, and bad options are errors") {
    RawPath raw;
    raw.name = "steps";
    raw.kind = PathKind::kStep;
    raw.points = {{0, 0, 0}, {1, 2, 0}, {3, 1, 0}};
    const BakedPath step = bake(raw);
    SvgOptions o;
    o.layers = {true, true, true, true, true, true};
    Result<std::string> svg = write_svg({{&step, {}}}, o);
    REQUIRE(svg.ok());
    const XmlCheck xml = check_xml(svg.value());
    REQUIRE(xml.ok);
    int dots = 0;
    for (const XmlElement& e : xml.elements) dots += e.name == "circle" && e.attributes.at("r") != "" ? 1 : 0;
    CHECK(dots >= 3);
    CHECK(svg.value().find("class=\"step\"") != std::string::npos);
    CHECK(find_curve(xml, 0) == nullptr);
    // An empty picture is still valid.
    CHECK(check_xml(write_svg({}, SvgOptions{}).value()).ok);
    o.width_px = 0;
    CHECK(write_svg({{&step, {}}}, o).status().code() == ErrorCode::kOutOfRange);
    o.width_px = 960;
    o.curvature_pieces = 0;
    CHECK(write_svg({{&step, {}}}, o).status().location() == "curvature_pieces");
    CHECK(write_svg({{nullptr, {}}}, SvgOptions{}).status().code() == ErrorCode::kMissingField);
    SvgPlane plane = SvgPlane::kXY;
    CHECK(parse_svg_plane("yz", &plane));
    CHECK(plane == SvgPlane::kYZ);
    CHECK_FALSE(parse_svg_plane("zx", &plane));
  }

  TEST_CASE("rail layers: frames as small axes and a speed heat-map, per rail") {
    RawPath raw;
    raw.name = "track";
    raw.kind = PathKind::kCatmullRom;
    raw.points = {{0, 0, 0}, {4, 1, 2}, {8, 0, -1}, {12, 2, 0}};
    RawRail eased;
    eased.name = "eased";
    eased.path = "track";
    eased.timing.mode = TimingMode::kDuration;
    eased.timing.duration = 6.0;
    eased.timing.ease.kind = Ease::Kind::kSmoothstep;
    eased.timing.ease.name = "smoothstep";
    eased.orientation.forward = ForwardAxis::kPosX;
    RawRail steady;
    steady.name = "steady";
    steady.path = "track";
    steady.timing.mode = TimingMode::kSpeed;
    steady.timing.speed = 1.5;
    steady.timing.start = 2.0;
    Result<RailSet> set = build_rail_set({raw}, {eased, steady});
    REQUIRE(set.ok());
    const BakedPath path = bake(raw);
    const std::vector<SvgRail> rails = {{&set.value(), 0, eased.orientation.forward},
                                        {&set.value(), 1, steady.orientation.forward}};
    SvgOptions o;
    o.plane = SvgPlane::kXZ;
    o.layers = {true, true, true, true, true, true, true, true};
    o.speed_pieces = 50;
    o.frame_axis_length = 0.75;
    const std::string svg = write_svg({{&path, raw.points}}, o, rails).value();
    const XmlCheck xml = check_xml(svg);
    INFO(xml.error);
    REQUIRE(xml.ok);

    // Frames: 2 axis lines per frame, N from each rail's duration, grouped per rail in order.
    std::vector<std::vector<const XmlElement*>> forward_lines, up_lines;
    std::vector<const XmlElement*> pieces;
    for (const XmlElement& e : xml.elements) {
      auto c = e.attributes.find("class");
      if (c == e.attributes.end()) continue;
      if (c->second == "rail-frames") {
        forward_lines.emplace_back();
        up_lines.emplace_back();
      }
      if (c->second == "frame-forward" || c->second == "frame-up") {
        REQUIRE(e.name == "line");
        REQUIRE_FALSE(forward_lines.empty());
        (c->second == "frame-forward" ? forward_lines : up_lines).back().push_back(&e);
      }
      if (c->second == "speed-piece") pieces.push_back(&e);
    }
    REQUIRE(forward_lines.size() == 2);
    for (std::size_t r = 0; r < 2; ++r) {
      const BakedRail& rail = set->rails()[r];
      const int n = svg_auto_frame_count(rail.duration());
      CHECK(n >= 3);
      CHECK(n <= 24);
      CHECK(forward_lines[r].size() == static_cast<std::size_t>(n));
      CHECK(up_lines[r].size() == static_cast<std::size_t>(n));
    }
    // One axis line: the projected sample position and position + L * (rotation * local forward).
    {
      const BakedRail& rail = set->rails()[0];
      const int n = svg_auto_frame_count(rail.duration());
      const int k = n / 2 - 1;
      const RailSample s = set->sample(0, rail.start_time() + rail.duration() * k / (n - 1), nullptr, SampleFields::kVelocities);
      const glm::dvec3 p = s.transform.position;
      const glm::dvec3 end = p + o.frame_axis_length * (s.transform.rotation * forward_axis_vector(ForwardAxis::kPosX));
      const XmlElement& line = *forward_lines[0][static_cast<std::size_t>(k)];
      CHECK(std::stod(line.attributes.at("x1")) == doctest::Approx(p.x).epsilon(1e-12));
      CHECK(std::stod(line.attributes.at("y1")) == doctest::Approx(p.z).epsilon(1e-12));
      CHECK(std::stod(line.attributes.at("x2")) == doctest::Approx(end.x).epsilon(1e-12));
      CHECK(std::stod(line.attributes.at("y2")) == doctest::Approx(end.z).epsilon(1e-12));
      const glm::dvec3 up_end = p + o.frame_axis_length * (s.transform.rotation * local_up_vector(ForwardAxis::kPosX));
      const XmlElement& up = *up_lines[0][static_cast<std::size_t>(k)];
      CHECK(std::stod(up.attributes.at("x2")) == doctest::Approx(up_end.x).epsilon(1e-12));
      CHECK(std::stod(up.attributes.at("y2")) == doctest::Approx(up_end.z).epsilon(1e-12));
    }

    // Speed: M pieces per rail; the fastest (|velocity| at its middle time) has the top colour.
    REQUIRE(pieces.size() == 2 * static_cast<std::size_t>(o.speed_pieces));
    double fastest = -1.0, slowest = 1e300;
    std::size_t fastest_at = 0, slowest_at = 0;
    for (std::size_t r = 0; r < 2; ++r) {
      const BakedRail& rail = set->rails()[r];
      for (int k = 0; k < o.speed_pieces; ++k) {
        const double t = rail.start_time() + rail.duration() * (k + 0.5) / o.speed_pieces;
        const double v = glm::length(set->sample(r, t, nullptr, SampleFields::kVelocities).velocity);
        const std::size_t at = r * static_cast<std::size_t>(o.speed_pieces) + static_cast<std::size_t>(k);
        if (v > fastest) fastest = v, fastest_at = at;
        if (v < slowest) slowest = v, slowest_at = at;
      }
    }
    CHECK(fastest > slowest);
    CHECK(pieces[fastest_at]->attributes.at("stroke") == "#fde725");  // the ramp's top colour
    CHECK(pieces[slowest_at]->attributes.at("stroke") == "#440154");  // and its bottom
    // The legend describes both layers, the speed range with the scale's gradient.
    bool frames_legend = false, speed_legend = false;
    for (const XmlElement& e : xml.elements) {
      frames_legend = frames_legend || (e.name == "text" && e.text.find("frames: local forward axis") == 0);
      speed_legend = speed_legend || (e.name == "text" && e.text.find("rail speed |velocity|") == 0);
    }
    CHECK(frames_legend);
    CHECK(speed_legend);
    CHECK(svg.find("fill=\"url(#speed-ramp)\"") != std::string::npos);

    // Explicit frame counts; no rails means no rail layers; bad rails and options are errors.
    o.frames_per_rail = 5;
    const XmlCheck five = check_xml(write_svg({{&path, {}}}, o, {rails[1]}).value());
    REQUIRE(five.ok);
    int five_lines = 0;
    for (const XmlElement& e : five.elements) five_lines += e.attributes.count("class") && e.attributes.at("class") == "frame-up";
    CHECK(five_lines == 5);
    const std::string plain = write_svg({{&path, {}}}, o).value();
    CHECK(check_xml(plain).ok);
    CHECK(plain.find("frame-forward") == std::string::npos);
    CHECK(plain.find("speed-piece") == std::string::npos);
    CHECK(write_svg({{&path, {}}}, o, {{&set.value(), 2, ForwardAxis::kNegZ}}).status().code() == ErrorCode::kOutOfRange);
    CHECK(write_svg({{&path, {}}}, o, {{nullptr, 0, ForwardAxis::kNegZ}}).status().code() == ErrorCode::kMissingField);
    o.speed_pieces = 0;
    CHECK(write_svg({{&path, {}}}, o, rails).status().location() == "speed_pieces");
    CHECK(svg_auto_frame_count(0.0) == 1);
    CHECK(svg_auto_frame_count(100.0) == 24);
  }

  TEST_CASE("the xml checker rejects what is not well-formed") {
    CHECK(check_xml("<a><b/></a>").ok);
    CHECK_FALSE(check_xml("<a><b></a>").ok);
    CHECK_FALSE(check_xml("<a x=1/>").ok);
    CHECK_FALSE(check_xml("<a x=\"1\" x=\"2\"/>").ok);
    CHECK_FALSE(check_xml("<a>&nbsp;</a>").ok);
    CHECK_FALSE(check_xml("<a/><b/>").ok);
    CHECK_FALSE(check_xml("<a>x < y</a>").ok);
  }
}
