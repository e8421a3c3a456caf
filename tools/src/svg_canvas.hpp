// The SVG text being written and how world points and sizes land on it: the view-plane projection,
// number formatting, escaping, the colour ramp, and sizes of strokes, dots and text that scale with
// the drawing. Private to svg.cpp and svg_layers.cpp.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pathrail/path/bezier.hpp"
#include "pathrail/tools/svg.hpp"

namespace pathrail::svg_detail {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

Vec2 project(const glm::dvec3& p, SvgPlane plane);

/// Shortest round-trip decimal; "0" for -0 so the text stays tidy.
std::string num(double v);
/// A short human-readable number for labels.
std::string label_num(double v);
/// Text for XML character data and attribute values.
std::string escape(const std::string& s);
/// Viridis-like colour ramp, t in [0, 1]: "#rrggbb".
std::string ramp(double t);

/// Projected bounds of the picture.
struct Bounds {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -std::numeric_limits<double>::infinity(), max_y = max_x;
  void add(Vec2 p);
  bool empty() const { return !(min_x <= max_x); }
};

/// The document: its text, the plane it projects onto, the sizes derived from the drawing's extent
/// and, once frame_view() has run, the view box.
struct Canvas {
  Canvas(SvgPlane plane, double extent);

  SvgPlane plane;
  double margin;
  double unit;  // sizes of strokes, dots and text scale with the drawing
  double stroke;
  double font;
  double line_height;

  /// The view box: the drawing (the bounds plus the margin; y flipped, world +up is drawn up) and
  /// below it `legend_lines` lines of legend, the longest `longest_legend_line` characters.
  void frame_view(const Bounds& box, std::size_t legend_lines, std::size_t longest_legend_line);
  double view_x = 0.0, view_top = 0.0, view_w = 0.0, view_h = 0.0;
  double draw_h = 0.0;  // height of the drawing above the legend

  /// Where world point p lands.
  Vec2 at(const glm::dvec3& p) const { return project(p, plane); }

  /// Appends s and a newline.
  void line(const std::string& s) { text += s + "\n"; }
  /// Appends s as it is.
  void append(const std::string& s) { text += s; }
  /// Appends ` xn="x" yn="y"`.
  void point_attr(const char* xn, const char* yn, Vec2 p);
  /// A filled circle without outline: `<circle cx cy r fill stroke="none"/>` and a newline.
  void dot(Vec2 centre, double radius, const char* fill);

  std::string text;
};

/// "x y".
std::string coordinates(Vec2 p);
/// ` x="" y="" width="" height=""` of the square of half-side r about centre.
std::string square_attrs(Vec2 centre, double r);
/// Path data "M x y L x y ..." through the projected points; empty for none.
std::string polyline_data(const Canvas& canvas, const std::vector<glm::dvec3>& points);
/// Path data " C x1 y1 x2 y2 x3 y3" of the segment after its start point.
std::string cubic_data(const Canvas& canvas, const BezierSegment& s);

}  // namespace pathrail::svg_detail
