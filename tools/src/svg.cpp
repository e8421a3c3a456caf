#include "pathrail/tools/svg.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "svg_canvas.hpp"
#include "svg_layers.hpp"
#include "svg_scene.hpp"

namespace pathrail {

namespace {

// kOutOfRange for options outside their ranges or a rail index past the end, kMissingField for a
// null path or rail set.
Status check_inputs(const std::vector<SvgPath>& paths, const SvgOptions& options, const std::vector<SvgRail>& rails) {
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
  return Status();
}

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
  using namespace svg_detail;
  if (Status s = check_inputs(paths, options, rails); !s.ok()) return s;
  const SvgLayers& layers = options.layers;

  const RailSamples samples = sample_rails(rails, options);
  Bounds box = picture_bounds(paths, options, samples);
  if (box.empty()) box.add({0.0, 0.0});
  double extent = std::max(box.max_x - box.min_x, box.max_y - box.min_y);
  if (!(extent > 0.0) || !std::isfinite(extent)) extent = 1.0;
  const double tolerance = options.flatten_tolerance > 0.0 ? options.flatten_tolerance : 1e-3 * extent;
  const double axis_length = options.frame_axis_length > 0.0 ? options.frame_axis_length : 0.04 * extent;

  // Analyses done up front so the legend can report them.
  const PathAnalysis analysis = analyze_paths(paths, options, tolerance);
  const std::vector<LegendEntry> legend = legend_entries(paths, options, samples, analysis, tolerance, axis_length);
  std::size_t longest_legend_line = 0;
  for (const LegendEntry& entry : legend) longest_legend_line = std::max(longest_legend_line, entry.text.size());

  Canvas canvas(options.plane, extent);
  canvas.frame_view(box, legend.size(), longest_legend_line);
  write_document_start(canvas, options, layers.curvature, samples.any_speed);
  begin_world_group(canvas);
  if (samples.any_speed) draw_speed(canvas, samples);
  if (layers.curvature) draw_curvature(canvas, paths, options.curvature_pieces, analysis.max_curvature);
  if (layers.control_polygon) draw_control_polygon(canvas, paths);
  if (layers.handles) draw_handles(canvas, paths);
  draw_curves(canvas, paths);
  if (layers.flattened) draw_flattened(canvas, analysis);
  if (samples.any_frames) draw_frames(canvas, rails, samples, axis_length);
  if (layers.knots) draw_knots(canvas, paths, analysis);
  end_world_group(canvas);
  draw_labels(canvas, paths);
  if (!legend.empty()) draw_legend(canvas, legend);
  write_document_end(canvas);
  return std::move(canvas.text);
}

}  // namespace pathrail
