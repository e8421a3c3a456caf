// The parts of write_svg's document, one function per layer, each appending its <g> to the canvas.
// write_svg calls them in drawing order (later layers are drawn over earlier ones). Private to
// svg.cpp.
#pragma once

#include <string>
#include <vector>

#include "pathrail/tools/svg.hpp"
#include "svg_canvas.hpp"
#include "svg_scene.hpp"

namespace pathrail::svg_detail {

struct LegendEntry {
  std::string swatch;  // fill colour or url(#gradient)
  std::string text;
};

/// The legend's lines (drawn below the picture, outside the flipped group), given the frame axis
/// length and the flattening tolerance in use.
std::vector<LegendEntry> legend_entries(const std::vector<SvgPath>& paths, const SvgOptions& options,
                                        const RailSamples& rails, const PathAnalysis& analysis, double tolerance,
                                        double axis_length);

/// XML declaration, <svg> with the view box and a size of width_px, title, description, the white
/// background, and the gradients of the heat-maps in use.
void write_document_start(Canvas& canvas, const SvgOptions& options, bool curvature_ramp, bool speed_ramp);
/// The group that flips y, so world +up is drawn up and path data are world coordinates.
void begin_world_group(Canvas& canvas);
void end_world_group(Canvas& canvas);

void draw_speed(Canvas& canvas, const RailSamples& rails);
void draw_curvature(Canvas& canvas, const std::vector<SvgPath>& paths, int pieces, double max_curvature);
void draw_control_polygon(Canvas& canvas, const std::vector<SvgPath>& paths);
void draw_handles(Canvas& canvas, const std::vector<SvgPath>& paths);
void draw_curves(Canvas& canvas, const std::vector<SvgPath>& paths);
void draw_flattened(Canvas& canvas, const PathAnalysis& analysis);
void draw_frames(Canvas& canvas, const std::vector<SvgRail>& rails, const RailSamples& samples, double axis_length);
void draw_knots(Canvas& canvas, const std::vector<SvgPath>& paths, const PathAnalysis& analysis);
void draw_labels(Canvas& canvas, const std::vector<SvgPath>& paths);
void draw_legend(Canvas& canvas, const std::vector<LegendEntry>& legend);
/// </svg>.
void write_document_end(Canvas& canvas);

}  // namespace pathrail::svg_detail
