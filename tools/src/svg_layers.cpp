#include "svg_layers.hpp"

#include <cstddef>

#include <glm/gtc/quaternion.hpp>

#include "pathrail/rail/frames.hpp"

namespace pathrail::svg_detail {

namespace {

const char* const kFrameForwardColour = "#b2182b";
const char* const kFrameUpColour = "#2166ac";

// The Bézier control points of a path in order, each join once.
std::vector<glm::dvec3> bezier_control_points(const BakedPath& path) {
  std::vector<glm::dvec3> points;
  for (const BezierSegment& s : path.segments())
    for (int k = points.empty() ? 0 : 1; k < 4; ++k) points.push_back(s.p[k]);
  return points;
}

std::string curve_legend_text(const std::vector<SvgPath>& paths, SvgPlane plane) {
  return "curve: exact cubic Bezier (plane " + std::string(svg_plane_name(plane)) + ", " +
         std::to_string(paths.size()) + (paths.size() == 1 ? " path)" : " paths)");
}

std::string flattened_legend_text(const BakedPath& path, const Polyline& polyline, double tolerance) {
  return "flattened '" + path.name() + "' (tolerance " + label_num(tolerance) +
         "): " + std::to_string(polyline.points.size() - 1) + " edges, " +
         std::to_string(polyline.points.size() - (path.closed() ? 1 : 0)) + " vertices";
}

// Frames per rail, "'name' N, 'name' N".
std::string frame_counts(const RailSamples& rails) {
  std::string counts;
  for (const RailInfo& ri : rails.rails)
    counts += (counts.empty() ? "" : ", ") + ("'" + ri.name + "' ") + std::to_string(ri.frames.size());
  return counts;
}

}  // namespace

std::vector<LegendEntry> legend_entries(const std::vector<SvgPath>& paths, const SvgOptions& options,
                                        const RailSamples& rails, const PathAnalysis& analysis, double tolerance,
                                        double axis_length) {
  const SvgLayers& layers = options.layers;
  std::vector<LegendEntry> legend;
  if (!layers.legend) return legend;
  legend.push_back({"#1a1a1a", curve_legend_text(paths, options.plane)});
  if (layers.control_polygon) legend.push_back({"#888888", "control polygon (authored points)"});
  if (layers.handles) legend.push_back({"#9467bd", "tangent handles p0-p1, p3-p2"});
  if (layers.knots)
    for (int k = 0; k < kKnotClassCount; ++k)
      if (analysis.has_class[k]) legend.push_back({kKnotClasses[k].colour, std::string("knot: ") + kKnotClasses[k].description});
  if (layers.flattened)
    for (std::size_t i = 0; i < paths.size(); ++i)
      if (analysis.paths[i].has_polyline)
        legend.push_back({"#e377c2", flattened_legend_text(*paths[i].path, analysis.paths[i].polyline, tolerance)});
  if (layers.curvature)
    legend.push_back({"url(#curvature-ramp)", "curvature 0 .. " + label_num(analysis.max_curvature) +
                                                  " per world unit, dark to bright (95th percentile; brighter is clamped)"});
  if (rails.any_frames) {
    legend.push_back({kFrameForwardColour, "frames: local forward axis, length " + label_num(axis_length) +
                                               " (evenly over the duration: " + frame_counts(rails) + ")"});
    legend.push_back({kFrameUpColour, "frames: local up axis"});
  }
  if (rails.any_speed)
    legend.push_back({"url(#speed-ramp)", "rail speed |velocity| " + label_num(rails.min_speed) + " .. " +
                                              label_num(rails.max_speed) + " world units/s, dark to bright (" +
                                              std::to_string(options.speed_pieces) + " pieces per rail)"});
  return legend;
}

namespace {

void write_gradient(Canvas& canvas, const char* id) {
  canvas.line(std::string("<linearGradient id=\"") + id + "\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">");
  for (int k = 0; k <= 4; ++k)
    canvas.line("<stop offset=\"" + num(k / 4.0) + "\" stop-color=\"" + ramp(k / 4.0) + "\"/>");
  canvas.line("</linearGradient>");
}

}  // namespace

void write_document_start(Canvas& canvas, const SvgOptions& options, bool curvature_ramp, bool speed_ramp) {
  const double height_px = options.width_px * canvas.view_h / canvas.view_w;
  const std::string view_x = num(canvas.view_x), view_top = num(canvas.view_top), view_w = num(canvas.view_w),
                    view_h = num(canvas.view_h);
  canvas.line("<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>");
  canvas.line("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + label_num(options.width_px) +
              "\" height=\"" + label_num(height_px) + "\" viewBox=\"" + view_x + " " + view_top + " " + view_w + " " +
              view_h + "\">");
  canvas.line("<title>" + escape(options.title) + "</title>");
  canvas.line("<desc>Written by pathrail. Curves are exact cubic Bezier segments in world coordinates, plane " +
              std::string(svg_plane_name(options.plane)) + " (first axis right, second up).</desc>");
  canvas.line("<rect x=\"" + view_x + "\" y=\"" + view_top + "\" width=\"" + view_w + "\" height=\"" + view_h +
              "\" fill=\"#ffffff\"/>");
  if (!curvature_ramp && !speed_ramp) return;
  canvas.line("<defs>");
  if (curvature_ramp) write_gradient(canvas, "curvature-ramp");
  if (speed_ramp) write_gradient(canvas, "speed-ramp");
  canvas.line("</defs>");
}

void begin_world_group(Canvas& canvas) {
  canvas.line("<g transform=\"scale(1,-1)\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">");
}

void end_world_group(Canvas& canvas) { canvas.line("</g>"); }

// Rail speed heat-map: the widest strokes, under everything else.
void draw_speed(Canvas& canvas, const RailSamples& rails) {
  canvas.line("<g class=\"speed\" stroke-width=\"" + num(7.0 * canvas.stroke) + "\">");
  const double min_speed = rails.min_speed, max_speed = rails.max_speed;
  for (const RailInfo& ri : rails.rails) {
    if (ri.speeds.empty()) continue;
    canvas.line("<g class=\"rail-speed\"><title>" + escape(ri.name) + " (speed)</title>");
    for (std::size_t k = 0; k < ri.speeds.size(); ++k) {
      const double t = max_speed > min_speed ? (ri.speeds[k] - min_speed) / (max_speed - min_speed) : 1.0;
      canvas.append("<line class=\"speed-piece\"");
      canvas.point_attr("x1", "y1", canvas.at(ri.speed_points[k]));
      canvas.point_attr("x2", "y2", canvas.at(ri.speed_points[k + 1]));
      canvas.append(" stroke=\"" + ramp(t) + "\"/>\n");
    }
    canvas.line("</g>");
  }
  canvas.line("</g>");
}

// Curvature heat-map: wide strokes of sub-pieces, under everything but the speed.
void draw_curvature(Canvas& canvas, const std::vector<SvgPath>& paths, int pieces, double max_curvature) {
  canvas.line("<g class=\"curvature\" stroke-width=\"" + num(4.0 * canvas.stroke) + "\">");
  for (const SvgPath& sp : paths) {
    const BakedPath& path = *sp.path;
    if (path.kind() == PathKind::kStep) continue;
    for (const BezierSegment& s : path.segments()) {
      BezierSegment rest = s;
      for (int k = 0; k < pieces; ++k) {
        BezierSegment piece;
        const int left = pieces - k;
        if (left > 1) split(rest, 1.0 / left, &piece, &rest);
        else piece = rest;
        const double kappa = curvature(s, (k + 0.5) / pieces);
        canvas.line("<path stroke=\"" + ramp(max_curvature > 0.0 ? kappa / max_curvature : 0.0) + "\" d=\"M " +
                    coordinates(canvas.at(piece.p[0])) + cubic_data(canvas, piece) + "\"/>");
      }
    }
  }
  canvas.line("</g>");
}

void draw_control_polygon(Canvas& canvas, const std::vector<SvgPath>& paths) {
  canvas.line("<g class=\"control-polygon\" stroke=\"#888888\" stroke-width=\"" + num(0.5 * canvas.stroke) +
              "\" stroke-dasharray=\"" + num(1.5 * canvas.unit) + " " + num(canvas.unit) + "\">");
  for (const SvgPath& sp : paths) {
    const std::vector<glm::dvec3> pts =
        sp.control_polygon.empty() ? bezier_control_points(*sp.path) : sp.control_polygon;
    if (pts.empty()) continue;
    std::string d = polyline_data(canvas, pts);
    if (sp.path->closed() && !sp.control_polygon.empty()) d += " Z";
    canvas.line("<path d=\"" + d + "\"/>");
    for (const glm::dvec3& p : pts) canvas.dot(canvas.at(p), 0.6 * canvas.unit, "#888888");
  }
  canvas.line("</g>");
}

void draw_handles(Canvas& canvas, const std::vector<SvgPath>& paths) {
  canvas.line("<g class=\"handles\" stroke=\"#9467bd\" stroke-width=\"" + num(0.4 * canvas.stroke) + "\">");
  for (const SvgPath& sp : paths) {
    if (sp.path->kind() == PathKind::kStep) continue;
    for (const BezierSegment& s : sp.path->segments()) {
      const Vec2 p0 = canvas.at(s.p[0]), p1 = canvas.at(s.p[1]), p2 = canvas.at(s.p[2]), p3 = canvas.at(s.p[3]);
      canvas.line("<path d=\"M " + coordinates(p0) + " L " + coordinates(p1) + " M " + coordinates(p3) + " L " +
                  coordinates(p2) + "\"/>");
      for (const Vec2& q : {p1, p2})
        canvas.line("<rect" + square_attrs(q, 0.5 * canvas.unit) + " fill=\"#9467bd\" stroke=\"none\"/>");
    }
  }
  canvas.line("</g>");
}

namespace {

// A step path's held values: dots, with dashed lines marking each jump.
void draw_step(Canvas& canvas, const BakedPath& path) {
  std::vector<glm::dvec3> keys;
  for (const BezierSegment& s : path.segments()) keys.push_back(s.p[0]);
  keys.push_back(path.end_point());
  canvas.line("<path class=\"step\" stroke-dasharray=\"" + num(canvas.unit) + " " + num(canvas.unit) + "\" d=\"" +
              polyline_data(canvas, keys) + "\"><title>" + escape(path.name()) +
              " (step: held values)</title></path>");
  for (const glm::dvec3& p : keys) canvas.dot(canvas.at(p), canvas.unit, "#1a1a1a");
}

void draw_curve(Canvas& canvas, const BakedPath& path) {
  std::string d = "M " + coordinates(canvas.at(path.segments().front().p[0]));
  for (const BezierSegment& s : path.segments()) d += cubic_data(canvas, s);
  if (path.closed()) d += " Z";
  canvas.line("<path class=\"curve\" d=\"" + d + "\"><title>" + escape(path.name()) + " (" +
              path_kind_name(path.kind()) + ")</title></path>");
}

}  // namespace

void draw_curves(Canvas& canvas, const std::vector<SvgPath>& paths) {
  canvas.line("<g class=\"curves\" stroke=\"#1a1a1a\" stroke-width=\"" + num(canvas.stroke) + "\">");
  for (const SvgPath& sp : paths) {
    if (drawn_as_curve(*sp.path)) draw_curve(canvas, *sp.path);
    else draw_step(canvas, *sp.path);
  }
  canvas.line("</g>");
}

void draw_flattened(Canvas& canvas, const PathAnalysis& analysis) {
  canvas.line("<g class=\"flattened\" stroke=\"#e377c2\" stroke-width=\"" + num(0.4 * canvas.stroke) + "\">");
  for (const PathInfo& info : analysis.paths) {
    if (!info.has_polyline) continue;
    canvas.line("<path d=\"" + polyline_data(canvas, info.polyline.points) + "\"/>");
    for (const glm::dvec3& p : info.polyline.points) canvas.dot(canvas.at(p), 0.3 * canvas.unit, "#e377c2");
  }
  canvas.line("</g>");
}

void draw_frames(Canvas& canvas, const std::vector<SvgRail>& rails, const RailSamples& samples, double axis_length) {
  canvas.line("<g class=\"frames\" stroke-width=\"" + num(0.6 * canvas.stroke) + "\">");
  for (std::size_t r = 0; r < rails.size(); ++r) {
    const RailInfo& ri = samples.rails[r];
    if (ri.frames.empty()) continue;
    const glm::dvec3 forward = forward_axis_vector(rails[r].forward), up = local_up_vector(rails[r].forward);
    canvas.line("<g class=\"rail-frames\"><title>" + escape(ri.name) + " (frames)</title>");
    for (const RailSample& f : ri.frames) {
      const glm::dvec3& p = f.transform.position;
      const glm::dquat& q = f.transform.rotation;
      for (int axis = 0; axis < 2; ++axis) {
        const glm::dvec3 end = p + axis_length * (q * (axis == 0 ? forward : up));
        canvas.append(axis == 0 ? "<line class=\"frame-forward\"" : "<line class=\"frame-up\"");
        canvas.point_attr("x1", "y1", canvas.at(p));
        canvas.point_attr("x2", "y2", canvas.at(end));
        canvas.append(std::string(" stroke=\"") + (axis == 0 ? kFrameForwardColour : kFrameUpColour) + "\"/>\n");
      }
    }
    canvas.line("</g>");
  }
  canvas.line("</g>");
}

void draw_knots(Canvas& canvas, const std::vector<SvgPath>& paths, const PathAnalysis& analysis) {
  canvas.line("<g class=\"knots\" stroke=\"#ffffff\" stroke-width=\"" + num(0.2 * canvas.stroke) + "\">");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const BakedPath& path = *paths[i].path;
    if (!drawn_as_curve(path)) continue;
    for (const JoinContinuity& j : analysis.paths[i].joins) {
      const KnotClass& k = kKnotClasses[knot_class(j)];
      canvas.append(std::string("<circle class=\"knot-") + k.name + "\"");
      canvas.point_attr("cx", "cy", canvas.at(path.segments()[j.knot % path.segment_count()].p[0]));
      canvas.append(" r=\"" + num(1.1 * canvas.unit) + "\" fill=\"" + k.colour + "\"/>\n");
    }
    if (!path.closed())
      for (const glm::dvec3& p : {path.start_point(), path.end_point()})
        canvas.line("<rect class=\"knot-end\"" + square_attrs(canvas.at(p), 1.0 * canvas.unit) +
                    " fill=\"#000000\"/>");
  }
  canvas.line("</g>");
}

// Path names next to their start points (outside the flip, so text reads upright).
void draw_labels(Canvas& canvas, const std::vector<SvgPath>& paths) {
  canvas.line("<g class=\"labels\" font-family=\"sans-serif\" font-size=\"" + num(canvas.font) +
              "\" fill=\"#1a1a1a\">");
  for (const SvgPath& sp : paths) {
    const Vec2 q = canvas.at(sp.path->start_point());
    canvas.line("<text x=\"" + num(q.x + 1.5 * canvas.unit) + "\" y=\"" + num(-q.y - 1.5 * canvas.unit) + "\">" +
                escape(sp.path->name()) + "</text>");
  }
  canvas.line("</g>");
}

void draw_legend(Canvas& canvas, const std::vector<LegendEntry>& legend) {
  const double top = canvas.view_top + canvas.draw_h;
  const double font = canvas.font;
  canvas.line("<g class=\"legend\" font-family=\"sans-serif\" font-size=\"" + num(font) + "\" fill=\"#1a1a1a\">");
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double y = top + canvas.line_height * (static_cast<double>(k) + 0.8);
    const double x = canvas.view_x + canvas.margin;
    canvas.line("<rect x=\"" + num(x) + "\" y=\"" + num(y - 0.8 * font) + "\" width=\"" + num(3 * font) +
                "\" height=\"" + num(0.8 * font) + "\" fill=\"" + legend[k].swatch + "\"/>");
    canvas.line("<text x=\"" + num(x + 4 * font) + "\" y=\"" + num(y) + "\">" + escape(legend[k].text) + "</text>");
  }
  canvas.line("</g>");
}

void write_document_end(Canvas& canvas) { canvas.line("</svg>"); }

}  // namespace pathrail::svg_detail
