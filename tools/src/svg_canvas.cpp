#include "svg_canvas.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pathrail::svg_detail {

Vec2 project(const glm::dvec3& p, SvgPlane plane) {
  switch (plane) {
    case SvgPlane::kXY: return {p.x, p.y};
    case SvgPlane::kXZ: return {p.x, p.z};
    case SvgPlane::kYZ: return {p.y, p.z};
  }
  return {p.x, p.y};
}

std::string num(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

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

void Bounds::add(Vec2 p) {
  min_x = std::min(min_x, p.x);
  min_y = std::min(min_y, p.y);
  max_x = std::max(max_x, p.x);
  max_y = std::max(max_y, p.y);
}

Canvas::Canvas(SvgPlane plane_, double extent)
    : plane(plane_),
      margin(0.06 * extent),
      unit(extent / 100.0),
      stroke(0.35 * unit),
      font(2.2 * unit),
      line_height(1.5 * font) {}

void Canvas::frame_view(const Bounds& box, std::size_t legend_lines, std::size_t longest_legend_line) {
  view_x = box.min_x - margin;
  view_w = (box.max_x - box.min_x) + 2.0 * margin;
  // Wide enough for the legend's longest line (about 0.6 em per character, after a 4 em swatch).
  if (legend_lines > 0)
    view_w = std::max(view_w, 2.0 * margin + font * (4.0 + 0.6 * static_cast<double>(longest_legend_line)));
  view_top = -(box.max_y + margin);  // flipped
  draw_h = (box.max_y - box.min_y) + 2.0 * margin;
  const double legend_h = legend_lines == 0 ? 0.0 : line_height * static_cast<double>(legend_lines) + font;
  view_h = draw_h + legend_h;
}

void Canvas::point_attr(const char* xn, const char* yn, Vec2 p) {
  text += std::string(" ") + xn + "=\"" + num(p.x) + "\" " + yn + "=\"" + num(p.y) + "\"";
}

void Canvas::dot(Vec2 centre, double radius, const char* fill) {
  text += "<circle";
  point_attr("cx", "cy", centre);
  text += " r=\"" + num(radius) + "\" fill=\"" + fill + "\" stroke=\"none\"/>\n";
}

std::string coordinates(Vec2 p) { return num(p.x) + " " + num(p.y); }

std::string square_attrs(Vec2 centre, double r) {
  return " x=\"" + num(centre.x - r) + "\" y=\"" + num(centre.y - r) + "\" width=\"" + num(2 * r) + "\" height=\"" +
         num(2 * r) + "\"";
}

std::string polyline_data(const Canvas& canvas, const std::vector<glm::dvec3>& points) {
  std::string d;
  for (const glm::dvec3& p : points) d += (d.empty() ? "M " : " L ") + coordinates(canvas.at(p));
  return d;
}

std::string cubic_data(const Canvas& canvas, const BezierSegment& s) {
  return " C " + coordinates(canvas.at(s.p[1])) + " " + coordinates(canvas.at(s.p[2])) + " " +
         coordinates(canvas.at(s.p[3]));
}

}  // namespace pathrail::svg_detail
