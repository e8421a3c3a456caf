#include "pathrail/tools/svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "pathrail/tools/continuity.hpp"
#include "pathrail/tools/flatten.hpp"

namespace pathrail {

namespace {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

Vec2 project(const glm::dvec3& p, SvgPlane plane) {
  switch (plane) {
    case SvgPlane::kXY: return {p.x, p.y};
    case SvgPlane::kXZ: return {p.x, p.z};
    case SvgPlane::kYZ: return {p.y, p.z};
  }
  return {p.x, p.y};
}

// Shortest round-trip decimal; "0" for -0 so the text stays tidy.
std::string num(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A short human-readable number for labels.
std::string label_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') out += '?';
        else out += ch;
    }
  }
  return out;
}

struct Bounds {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -std::numeric_limits<double>::infinity(), max_y = max_x;
  void add(Vec2 p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  bool empty() const { return !(min_x <= max_x); }
};

// Viridis-like colour ramp, t in [0, 1].
std::string ramp(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[16];
  int rgb[3];
  for (int k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

double curvature(const BezierSegment& s, double u) {
  const SegmentDerivatives d = evaluate_derivatives(s, u);
  const double speed = glm::length(d.d1);
  if (!(speed > 0.0)) return 0.0;
  const double k = glm::length(glm::cross(d.d1, d.d2)) / (speed * speed * speed);
  return std::isfinite(k) ? k : 0.0;
}

struct KnotClass {
  const char* name;
  const char* colour;
  const char* description;
};
const KnotClass kKnotClasses[] = {
    {"c2", "#2ca02c", "C2 join"},
    {"c1", "#1f77b4", "C1 join"},
    {"g1", "#ff7f0e", "G1 only (tangent direction kept, speed jumps)"},
    {"corner", "#d62728", "corner (C0/G0)"},
    {"end", "#000000", "open end"},
};

const char* const kFrameForwardColour = "#b2182b";
const char* const kFrameUpColour = "#2166ac";

// What the rail layers draw, sampled up front (the extent and the legend need it).
struct RailInfo {
  std::string name;
  std::vector<RailSample> frames;        // frames layer
  std::vector<glm::dvec3> speed_points;  // speed layer: M + 1 positions
  std::vector<double> speeds;            // speed layer: |velocity| at each piece's middle time
};

int knot_class(const JoinContinuity& j) {
  if (j.c >= 2) return 0;
  if (j.c == 1) return 1;
  if (j.g >= 1) return 2;
  return 3;
}

class Writer {
 public:
  std::string text;
  void line(const std::string& s) { text += s + "\n"; }
  void point_attr(const char* xn, const char* yn, Vec2 p) {
    text += std::string(" ") + xn + "=\"" + num(p.x) + "\" " + yn + "=\"" + num(p.y) + "\"";
  }
};

}  // namespace

const char* svg_plane_name(SvgPlane plane) noexcept {
  switch (plane) {
    case SvgPlane::kXY: return "xy";
    case SvgPlane::kXZ: return "xz";
    case SvgPlane::kYZ: return "yz";
  }
  return "xy";
}

int svg_auto_frame_count(double duration) noexcept {
  if (!(duration > 0.0) || !std::isfinite(duration)) return 1;
  return static_cast<int>(std::clamp(std::round(2.0 * std::min(duration, 1e6)) + 1.0, 3.0, 24.0));
}

bool parse_svg_plane(const std::string& name, SvgPlane* out) noexcept {
  for (SvgPlane p : {SvgPlane::kXY, SvgPlane::kXZ, SvgPlane::kYZ})
    if (name == svg_plane_name(p)) {
      *out = p;
      return true;
    }
  return false;
}

Result<std::string> write_svg(const std::vector<SvgPath>& paths, const SvgOptions& options,
                              const std::vector<SvgRail>& rails) {
  if (!(options.width_px > 0.0 && options.width_px <= 1e5))
    return Status(ErrorCode::kOutOfRange, "width_px", "the picture width must be in (0, 100000] pixels");
  if (options.curvature_pieces < 1 || options.curvature_pieces > 1024)
    return Status(ErrorCode::kOutOfRange, "curvature_pieces", "curvature pieces per segment must be in [1, 1024]");
  if (!std::isfinite(options.flatten_tolerance) || options.flatten_tolerance < 0.0)
    return Status(ErrorCode::kOutOfRange, "flatten_tolerance", "the flattening tolerance must be finite and >= 0");
  if (options.frames_per_rail < 0 || options.frames_per_rail > 1024)
    return Status(ErrorCode::kOutOfRange, "frames_per_rail", "frames per rail must be in [0, 1024]");
  if (options.speed_pieces < 1 || options.speed_pieces > 100000)
    return Status(ErrorCode::kOutOfRange, "speed_pieces", "speed pieces per rail must be in [1, 100000]");
  if (!std::isfinite(options.frame_axis_length) || options.frame_axis_length < 0.0)
    return Status(ErrorCode::kOutOfRange, "frame_axis_length", "the frame axis length must be finite and >= 0");
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (!paths[i].path) return Status(ErrorCode::kMissingField, "paths/" + std::to_string(i), "no path to draw");
  for (std::size_t i = 0; i < rails.size(); ++i) {
    if (!rails[i].set) return Status(ErrorCode::kMissingField, "rails/" + std::to_string(i), "no rail set to draw");
    if (rails[i].index >= rails[i].set->rails().size())
      return Status(ErrorCode::kOutOfRange, "rails/" + std::to_string(i), "rail index past the end of its set");
  }
  const SvgPlane plane = options.plane;
  const SvgLayers& layers = options.layers;

  // Rail samples: frames at evenly spaced times, speed pieces between consecutive samples.
  std::vector<RailInfo> rail_info(rails.size());
  double min_speed = std::numeric_limits<double>::infinity(), max_speed = -min_speed;
  for (std::size_t r = 0; r < rails.size(); ++r) {
    const RailSet& set = *rails[r].set;
    const std::size_t index = rails[r].index;
    const BakedRail& rail = set.rails()[index];
    RailInfo& ri = rail_info[r];
    ri.name = rail.name();
    const double start = rail.start_time(), duration = rail.duration();
    if (layers.frames) {
      const int n = options.frames_per_rail > 0 ? options.frames_per_rail : svg_auto_frame_count(duration);
      for (int k = 0; k < n; ++k) {
        const double t = n == 1 ? start : start + duration * k / (n - 1);
        ri.frames.push_back(set.sample(index, t));
      }
    }
    if (layers.speed) {
      const int m = options.speed_pieces;
      for (int k = 0; k <= m; ++k) ri.speed_points.push_back(set.sample(index, start + duration * k / m).transform.position);
      for (int k = 0; k < m; ++k) {
        const double v = glm::length(set.sample(index, start + duration * (k + 0.5) / m).velocity);
        const double speed = std::isfinite(v) ? v : 0.0;
        ri.speeds.push_back(speed);
        min_speed = std::min(min_speed, speed);
        max_speed = std::max(max_speed, speed);
      }
    }
  }

  // Extent: every Bézier control point (the hull holds the curve) and control-polygon point.
  Bounds box;
  for (const SvgPath& sp : paths) {
    const BakedPath& path = *sp.path;
    box.add(project(path.start_point(), plane));
    box.add(project(path.end_point(), plane));
    for (const BezierSegment& s : path.segments())
      for (const glm::dvec3& p : s.p) box.add(project(p, plane));
    if (layers.control_polygon)
      for (const glm::dvec3& p : sp.control_polygon) box.add(project(p, plane));
  }
  for (const RailInfo& ri : rail_info) {
    for (const RailSample& f : ri.frames) box.add(project(f.transform.position, plane));
    for (const glm::dvec3& p : ri.speed_points) box.add(project(p, plane));
  }
  if (box.empty()) box.add({0.0, 0.0});
  double extent = std::max(box.max_x - box.min_x, box.max_y - box.min_y);
  if (!(extent > 0.0) || !std::isfinite(extent)) extent = 1.0;
  const double margin = 0.06 * extent;
  const double unit = extent / 100.0;  // sizes of strokes, dots and text scale with the drawing
  const double stroke = 0.35 * unit;
  const double font = 2.2 * unit;
  const double line_height = 1.5 * font;
  const double tolerance = options.flatten_tolerance > 0.0 ? options.flatten_tolerance : 1e-3 * extent;
  const double axis_length = options.frame_axis_length > 0.0 ? options.frame_axis_length : 0.04 * extent;
  bool any_frames = false, any_speed = false;
  for (const RailInfo& ri : rail_info) {
    any_frames = any_frames || !ri.frames.empty();
    any_speed = any_speed || !ri.speeds.empty();
  }

  // Analyses done up front so the legend can report them.
  struct PathInfo {
    std::vector<JoinContinuity> joins;
    bool has_polyline = false;
    Polyline polyline;
  };
  std::vector<PathInfo> info(paths.size());
  std::vector<double> curvatures;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const BakedPath& path = *paths[i].path;
    const bool drawable = path.kind() != PathKind::kStep && path.segment_count() > 0;
    if (!drawable) continue;
    if (layers.knots) info[i].joins = analyze_continuity(path);
    if (layers.flattened) {
      FlattenOptions fo;
      fo.tolerance = tolerance;
      Result<Polyline> line = flatten_path(path, fo);
      if (line) {
        info[i].has_polyline = true;
        info[i].polyline = std::move(line).value();
      }
    }
    if (layers.curvature)
      for (const BezierSegment& s : path.segments())
        for (int k = 0; k < options.curvature_pieces; ++k)
          curvatures.push_back(curvature(s, (k + 0.5) / options.curvature_pieces));
  }
  // The colour scale tops out at the 95th percentile, so one sharp bend does not darken the rest.
  double max_curvature = 0.0;
  if (!curvatures.empty()) {
    std::sort(curvatures.begin(), curvatures.end());
    max_curvature = curvatures[(curvatures.size() - 1) * 95 / 100];
    if (!(max_curvature > 0.0)) max_curvature = curvatures.back();
  }
  bool has_class[5] = {false, false, false, false, false};
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const JoinContinuity& j : info[i].joins) has_class[knot_class(j)] = true;
    const BakedPath& path = *paths[i].path;
    if (layers.knots && !path.closed() && path.kind() != PathKind::kStep && path.segment_count() > 0) has_class[4] = true;
  }

  // Legend lines (drawn below the picture, outside the flipped group).
  std::vector<std::pair<std::string, std::string>> legend;  // (swatch colour or "", text)
  if (layers.legend) {
    legend.push_back({"#1a1a1a", "curve: exact cubic Bezier (plane " + std::string(svg_plane_name(plane)) + ", " +
                                     std::to_string(paths.size()) + (paths.size() == 1 ? " path)" : " paths)")});
    if (layers.control_polygon) legend.push_back({"#888888", "control polygon (authored points)"});
    if (layers.handles) legend.push_back({"#9467bd", "tangent handles p0-p1, p3-p2"});
    if (layers.knots)
      for (int k = 0; k < 5; ++k)
        if (has_class[k]) legend.push_back({kKnotClasses[k].colour, std::string("knot: ") + kKnotClasses[k].description});
    if (layers.flattened)
      for (std::size_t i = 0; i < paths.size(); ++i)
        if (info[i].has_polyline)
          legend.push_back({"#e377c2", "flattened '" + paths[i].path->name() + "' (tolerance " + label_num(tolerance) +
                                           "): " + std::to_string(info[i].polyline.points.size() - 1) +
                                           " edges, " +
                                           std::to_string(info[i].polyline.points.size() - (paths[i].path->closed() ? 1 : 0)) +
                                           " vertices"});
    if (layers.curvature)
      legend.push_back({"url(#curvature-ramp)", "curvature 0 .. " + label_num(max_curvature) +
                                                    " per world unit, dark to bright (95th percentile; brighter is clamped)"});
    if (any_frames) {
      std::string counts;
      for (const RailInfo& ri : rail_info)
        counts += (counts.empty() ? "" : ", ") + ("'" + ri.name + "' ") + std::to_string(ri.frames.size());
      legend.push_back({kFrameForwardColour, "frames: local forward axis, length " + label_num(axis_length) +
                                                 " (evenly over the duration: " + counts + ")"});
      legend.push_back({kFrameUpColour, "frames: local up axis"});
    }
    if (any_speed)
      legend.push_back({"url(#speed-ramp)", "rail speed |velocity| " + label_num(min_speed) + " .. " +
                                                label_num(max_speed) + " world units/s, dark to bright (" +
                                                std::to_string(options.speed_pieces) + " pieces per rail)"});
  }

  const double view_x = box.min_x - margin;
  double view_w = (box.max_x - box.min_x) + 2.0 * margin;
  // Wide enough for the legend's longest line (about 0.6 em per character, after a 4 em swatch).
  for (const auto& entry : legend)
    view_w = std::max(view_w, 2.0 * margin + font * (4.0 + 0.6 * static_cast<double>(entry.second.size())));
  const double view_top = -(box.max_y + margin);  // flipped
  const double draw_h = (box.max_y - box.min_y) + 2.0 * margin;
  const double legend_h = legend.empty() ? 0.0 : line_height * static_cast<double>(legend.size()) + font;
  const double view_h = draw_h + legend_h;
  const double height_px = options.width_px * view_h / view_w;

  Writer w;
  w.line("<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>");
  w.line("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + label_num(options.width_px) +
         "\" height=\"" + label_num(height_px) + "\" viewBox=\"" + num(view_x) + " " + num(view_top) + " " +
         num(view_w) + " " + num(view_h) + "\">");
  w.line("<title>" + escape(options.title) + "</title>");
  w.line("<desc>Written by pathrail. Curves are exact cubic Bezier segments in world coordinates, plane " +
         std::string(svg_plane_name(plane)) + " (first axis right, second up).</desc>");
  w.line("<rect x=\"" + num(view_x) + "\" y=\"" + num(view_top) + "\" width=\"" + num(view_w) + "\" height=\"" +
         num(view_h) + "\" fill=\"#ffffff\"/>");
  if (layers.curvature || any_speed) {
    w.line("<defs>");
    for (int g = 0; g < 2; ++g) {
      if (g == 0 ? !layers.curvature : !any_speed) continue;
      w.line(std::string("<linearGradient id=\"") + (g == 0 ? "curvature-ramp" : "speed-ramp") +
             "\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">");
      for (int k = 0; k <= 4; ++k)
        w.line("<stop offset=\"" + num(k / 4.0) + "\" stop-color=\"" + ramp(k / 4.0) + "\"/>");
      w.line("</linearGradient>");
    }
    w.line("</defs>");
  }
  w.line("<g transform=\"scale(1,-1)\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">");

  // Rail speed heat-map: the widest strokes, under everything else.
  if (any_speed) {
    w.line("<g class=\"speed\" stroke-width=\"" + num(7.0 * stroke) + "\">");
    for (const RailInfo& ri : rail_info) {
      if (ri.speeds.empty()) continue;
      w.line("<g class=\"rail-speed\"><title>" + escape(ri.name) + " (speed)</title>");
      for (std::size_t k = 0; k < ri.speeds.size(); ++k) {
        const double t = max_speed > min_speed ? (ri.speeds[k] - min_speed) / (max_speed - min_speed) : 1.0;
        w.text += "<line class=\"speed-piece\"";
        w.point_attr("x1", "y1", project(ri.speed_points[k], plane));
        w.point_attr("x2", "y2", project(ri.speed_points[k + 1], plane));
        w.text += " stroke=\"" + ramp(t) + "\"/>\n";
      }
      w.line("</g>");
    }
    w.line("</g>");
  }

  // Curvature heat-map: wide strokes of sub-pieces, under everything but the speed.
  if (layers.curvature) {
    w.line("<g class=\"curvature\" stroke-width=\"" + num(4.0 * stroke) + "\">");
    for (const SvgPath& sp : paths) {
      const BakedPath& path = *sp.path;
      if (path.kind() == PathKind::kStep) continue;
      for (const BezierSegment& s : path.segments()) {
        BezierSegment rest = s;
        for (int k = 0; k < options.curvature_pieces; ++k) {
          BezierSegment piece;
          const int left = options.curvature_pieces - k;
          if (left > 1) split(rest, 1.0 / left, &piece, &rest);
          else piece = rest;
          const double kappa = curvature(s, (k + 0.5) / options.curvature_pieces);
          const Vec2 a = project(piece.p[0], plane), b = project(piece.p[1], plane), c = project(piece.p[2], plane),
                     d = project(piece.p[3], plane);
          w.line("<path stroke=\"" + ramp(max_curvature > 0.0 ? kappa / max_curvature : 0.0) + "\" d=\"M " + num(a.x) +
                 " " + num(a.y) + " C " + num(b.x) + " " + num(b.y) + " " + num(c.x) + " " + num(c.y) + " " +
                 num(d.x) + " " + num(d.y) + "\"/>");
        }
      }
    }
    w.line("</g>");
  }

  if (layers.control_polygon) {
    w.line("<g class=\"control-polygon\" stroke=\"#888888\" stroke-width=\"" + num(0.5 * stroke) +
           "\" stroke-dasharray=\"" + num(1.5 * unit) + " " + num(unit) + "\">");
    for (const SvgPath& sp : paths) {
      std::vector<glm::dvec3> pts = sp.control_polygon;
      if (pts.empty())
        for (const BezierSegment& s : sp.path->segments())
          for (int k = pts.empty() ? 0 : 1; k < 4; ++k) pts.push_back(s.p[k]);
      if (pts.empty()) continue;
      std::string d;
      for (const glm::dvec3& p : pts) {
        const Vec2 q = project(p, plane);
        d += (d.empty() ? "M " : " L ") + num(q.x) + " " + num(q.y);
      }
      if (sp.path->closed() && !sp.control_polygon.empty()) d += " Z";
      w.line("<path d=\"" + d + "\"/>");
      for (const glm::dvec3& p : pts) {
        const Vec2 q = project(p, plane);
        w.text += "<circle";
        w.point_attr("cx", "cy", q);
        w.text += " r=\"" + num(0.6 * unit) + "\" fill=\"#888888\" stroke=\"none\"/>\n";
      }
    }
    w.line("</g>");
  }

  if (layers.handles) {
    w.line("<g class=\"handles\" stroke=\"#9467bd\" stroke-width=\"" + num(0.4 * stroke) + "\">");
    for (const SvgPath& sp : paths) {
      if (sp.path->kind() == PathKind::kStep) continue;
      for (const BezierSegment& s : sp.path->segments()) {
        const Vec2 p0 = project(s.p[0], plane), p1 = project(s.p[1], plane), p2 = project(s.p[2], plane),
                   p3 = project(s.p[3], plane);
        w.line("<path d=\"M " + num(p0.x) + " " + num(p0.y) + " L " + num(p1.x) + " " + num(p1.y) + " M " + num(p3.x) +
               " " + num(p3.y) + " L " + num(p2.x) + " " + num(p2.y) + "\"/>");
        for (const Vec2& q : {p1, p2}) {
          const double r = 0.5 * unit;
          w.line("<rect x=\"" + num(q.x - r) + "\" y=\"" + num(q.y - r) + "\" width=\"" + num(2 * r) + "\" height=\"" +
                 num(2 * r) + "\" fill=\"#9467bd\" stroke=\"none\"/>");
        }
      }
    }
    w.line("</g>");
  }

  // The curves.
  w.line("<g class=\"curves\" stroke=\"#1a1a1a\" stroke-width=\"" + num(stroke) + "\">");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const BakedPath& path = *paths[i].path;
    if (path.kind() == PathKind::kStep || path.segment_count() == 0) {
      // Held values: dots, with dashed lines marking each jump.
      std::vector<glm::dvec3> keys;
      for (const BezierSegment& s : path.segments()) keys.push_back(s.p[0]);
      keys.push_back(path.end_point());
      std::string d;
      for (const glm::dvec3& p : keys) {
        const Vec2 q = project(p, plane);
        d += (d.empty() ? "M " : " L ") + num(q.x) + " " + num(q.y);
      }
      w.line("<path class=\"step\" stroke-dasharray=\"" + num(unit) + " " + num(unit) + "\" d=\"" + d + "\"><title>" +
             escape(path.name()) + " (step: held values)</title></path>");
      for (const glm::dvec3& p : keys) {
        w.text += "<circle";
        w.point_attr("cx", "cy", project(p, plane));
        w.text += " r=\"" + num(unit) + "\" fill=\"#1a1a1a\" stroke=\"none\"/>\n";
      }
      continue;
    }
    const Vec2 start = project(path.segments().front().p[0], plane);
    std::string d = "M " + num(start.x) + " " + num(start.y);
    for (const BezierSegment& s : path.segments()) {
      const Vec2 b = project(s.p[1], plane), c = project(s.p[2], plane), e = project(s.p[3], plane);
      d += " C " + num(b.x) + " " + num(b.y) + " " + num(c.x) + " " + num(c.y) + " " + num(e.x) + " " + num(e.y);
    }
    if (path.closed()) d += " Z";
    w.line("<path class=\"curve\" d=\"" + d + "\"><title>" + escape(path.name()) + " (" + path_kind_name(path.kind()) +
           ")</title></path>");
  }
  w.line("</g>");

  if (layers.flattened) {
    w.line("<g class=\"flattened\" stroke=\"#e377c2\" stroke-width=\"" + num(0.4 * stroke) + "\">");
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (!info[i].has_polyline) continue;
      std::string d;
      for (const glm::dvec3& p : info[i].polyline.points) {
        const Vec2 q = project(p, plane);
        d += (d.empty() ? "M " : " L ") + num(q.x) + " " + num(q.y);
      }
      w.line("<path d=\"" + d + "\"/>");
      for (const glm::dvec3& p : info[i].polyline.points) {
        w.text += "<circle";
        w.point_attr("cx", "cy", project(p, plane));
        w.text += " r=\"" + num(0.3 * unit) + "\" fill=\"#e377c2\" stroke=\"none\"/>\n";
      }
    }
    w.line("</g>");
  }

  if (any_frames) {
    w.line("<g class=\"frames\" stroke-width=\"" + num(0.6 * stroke) + "\">");
    for (std::size_t r = 0; r < rails.size(); ++r) {
      const RailInfo& ri = rail_info[r];
      if (ri.frames.empty()) continue;
      const glm::dvec3 forward = forward_axis_vector(rails[r].forward), up = local_up_vector(rails[r].forward);
      w.line("<g class=\"rail-frames\"><title>" + escape(ri.name) + " (frames)</title>");
      for (const RailSample& f : ri.frames) {
        const glm::dvec3& p = f.transform.position;
        const glm::dquat& q = f.transform.rotation;
        for (int axis = 0; axis < 2; ++axis) {
          const glm::dvec3 end = p + axis_length * (q * (axis == 0 ? forward : up));
          w.text += axis == 0 ? "<line class=\"frame-forward\"" : "<line class=\"frame-up\"";
          w.point_attr("x1", "y1", project(p, plane));
          w.point_attr("x2", "y2", project(end, plane));
          w.text += std::string(" stroke=\"") + (axis == 0 ? kFrameForwardColour : kFrameUpColour) + "\"/>\n";
        }
      }
      w.line("</g>");
    }
    w.line("</g>");
  }

  if (layers.knots) {
    w.line("<g class=\"knots\" stroke=\"#ffffff\" stroke-width=\"" + num(0.2 * stroke) + "\">");
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const BakedPath& path = *paths[i].path;
      if (path.kind() == PathKind::kStep || path.segment_count() == 0) continue;
      for (const JoinContinuity& j : info[i].joins) {
        const KnotClass& k = kKnotClasses[knot_class(j)];
        const Vec2 q = project(path.segments()[j.knot % path.segment_count()].p[0], plane);
        w.text += std::string("<circle class=\"knot-") + k.name + "\"";
        w.point_attr("cx", "cy", q);
        w.text += " r=\"" + num(1.1 * unit) + "\" fill=\"" + k.colour + "\"/>\n";
      }
      if (!path.closed())
        for (const glm::dvec3& p : {path.start_point(), path.end_point()}) {
          const Vec2 q = project(p, plane);
          const double r = 1.0 * unit;
          w.line("<rect class=\"knot-end\" x=\"" + num(q.x - r) + "\" y=\"" + num(q.y - r) + "\" width=\"" + num(2 * r) +
                 "\" height=\"" + num(2 * r) + "\" fill=\"#000000\"/>");
        }
    }
    w.line("</g>");
  }
  w.line("</g>");

  // Path names next to their start points (outside the flip, so text reads upright).
  w.line("<g class=\"labels\" font-family=\"sans-serif\" font-size=\"" + num(font) + "\" fill=\"#1a1a1a\">");
  for (const SvgPath& sp : paths) {
    const Vec2 q = project(sp.path->start_point(), plane);
    w.line("<text x=\"" + num(q.x + 1.5 * unit) + "\" y=\"" + num(-q.y - 1.5 * unit) + "\">" + escape(sp.path->name()) +
           "</text>");
  }
  w.line("</g>");

  if (!legend.empty()) {
    const double top = view_top + draw_h;
    w.line("<g class=\"legend\" font-family=\"sans-serif\" font-size=\"" + num(font) + "\" fill=\"#1a1a1a\">");
    for (std::size_t k = 0; k < legend.size(); ++k) {
      const double y = top + line_height * (static_cast<double>(k) + 0.8);
      const double x = view_x + margin;
      w.line("<rect x=\"" + num(x) + "\" y=\"" + num(y - 0.8 * font) + "\" width=\"" + num(3 * font) +
               "\" height=\"" + num(0.8 * font) + "\" fill=\"" + legend[k].first + "\"/>");
      w.line("<text x=\"" + num(x + 4 * font) + "\" y=\"" + num(y) + "\">" + escape(legend[k].second) + "</text>");
    }
    w.line("</g>");
  }
  w.line("</svg>");
  return w.text;
}

}  // namespace pathrail
