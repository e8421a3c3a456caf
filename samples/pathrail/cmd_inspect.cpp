// pathrail inspect FILE [--json] [--tol T]
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "budget_options.hpp"
#include "cli_activity.hpp"
#include "cli_common.hpp"
#include "cli_output.hpp"
#include "cmd_gltf.hpp"
#include "commands.hpp"
#include "pathrail/core/printable.hpp"
#include "pathrail/rail/rail_builder.hpp"
#include "pathrail/tools/continuity.hpp"
#include "pathrail/path/path_builder.hpp"
#include "rail_support.hpp"
#include "sample_table.hpp"

namespace pathrail::cli {

namespace {

std::string describe_kind(const RawPath& raw) {
  std::string s = path_kind_name(raw.kind);
  if (raw.kind == PathKind::kCatmullRom) {
    s += raw.times.empty() ? " (alpha " + format_number(raw.alpha) : " (knots from times";
    s += ", tension " + format_number(raw.tension) + (raw.closed ? "" : std::string(", ends ") + end_mode_name(raw.ends)) + ")";
  } else if (raw.kind == PathKind::kHermite) {
    s += raw.tangents.empty() && raw.in_tangents.empty() ? " (catmull-rom tangents, tension " + format_number(raw.tension) + ")"
         : raw.tangents.empty() ? " (in/out tangents)" : " (tangents)";
  }
  return s;
}

std::string describe_timing(const RailTiming& t) {
  std::string s = timing_mode_name(t.mode);
  switch (t.mode) {
    case TimingMode::kSpeed: s += " " + format_number(t.speed) + " units/s"; break;
    case TimingMode::kDuration: s += " " + format_number(t.duration) + " s, ease " + (t.ease.name.empty() ? "cubic-bezier" : t.ease.name); break;
    case TimingMode::kDistanceKeys: s += " (" + std::to_string(t.distance_keys.size()) + " keys)"; break;
    case TimingMode::kKeys: break;
    case TimingMode::kProfile:  // speed-profile extension (H1): its limits; the duration is printed per rail
      s += " max speed " + format_number(t.max_speed) + " units/s, max acceleration " + format_number(t.max_acceleration);
      if (t.has_max_jerk) s += ", max jerk " + format_number(t.max_jerk);
      if (t.has_max_lateral_acceleration) s += ", max lateral acceleration " + format_number(t.max_lateral_acceleration);
      break;
    case TimingMode::kFollow:  // auto-dolly extension (H7): what it follows and how it is smoothed
      s += " rail \"" + t.target_rail + "\", smoothing " + format_number(t.smoothing_time) + " s";
      if (t.has_max_speed) s += ", max speed " + format_number(t.max_speed) + " units/s";
      s += ", " + format_number(t.rate) + " Hz";
      if (t.has_window) s += ", window " + format_number(t.window);
      break;
  }
  if (t.start != 0.0) s += ", start " + format_number(t.start) + " s";
  return s;
}

struct BuiltPath {
  const RawPath* raw;
  std::shared_ptr<const BakedPath> path;
  std::vector<JoinContinuity> joins;
};

// The report as text, written in one piece; names from the file are escaped (printable_text).
std::string text_report(const std::string& filename, const RailFile& file, const std::vector<BuiltPath>& built,
                        const RailSet& set) {
  std::string out;
  out += strprintf("%s: %zu path%s, %zu rail%s\n", printable_text(filename).c_str(), file.paths.size(), file.paths.size() == 1 ? "" : "s",
              file.rails.size(), file.rails.size() == 1 ? "" : "s");
  for (const BuiltPath& b : built) {
    const BakedPath& p = *b.path;
    out += strprintf("\npath \"%s\": %s, %s, %zu segment%s, length %s\n", printable_text(p.name()).c_str(), describe_kind(*b.raw).c_str(),
                p.closed() ? "closed" : "open", p.segment_count(), p.segment_count() == 1 ? "" : "s",
                format_number(p.length()).c_str());
    out += strprintf("  parameter: %s\n", p.has_times() ? "time (seconds)" : "global (segment i covers [i, i+1])");
    const ArcLengthTable& arc = p.arc_length_table();
    out += strprintf("  arc length table: %zu sub-intervals, max speed error %s (tolerance %s), %zu bytes\n",
                arc.subinterval_count(), format_number(arc.max_speed_error()).c_str(),
                format_number(ArcLengthOptions{}.tolerance).c_str(), arc.memory_bytes());
    for (std::size_t i = 0; i < p.segment_count(); ++i) {
      out += strprintf("  segment %zu: %s [%s, %s], length %s\n", i, p.has_times() ? "time" : "param",
                  format_number(p.knots()[i]).c_str(), format_number(p.knots()[i + 1]).c_str(),
                  format_number(p.cumulative_lengths()[i + 1] - p.cumulative_lengths()[i]).c_str());
    }
    for (const JoinContinuity& j : b.joins) {
      out += strprintf("  join at knot %zu%s: C%d G%d in %s parameter (tangent ratio %s, angle %s rad, curvature jump %s)\n",
                  j.knot, j.knot == 0 ? " (seam)" : "", j.c, j.g, continuity_parameter_name(j.parameter),
                  format_number(j.tangent_ratio).c_str(), format_number(j.tangent_angle).c_str(),
                  format_number(j.curvature_jump).c_str());
    }
  }
  for (const RawRail& r : file.rails) {
    out += strprintf("\nrail \"%s\" on path \"%s\": timing %s, wrap %s, orientation %s", printable_text(r.name).c_str(),
                printable_text(r.path).c_str(), printable_text(describe_timing(r.timing)).c_str(), wrap_mode_name(r.wrap), orientation_mode_name(r.orientation.mode));
    if (!r.roll.empty()) out += strprintf(", roll %zu keys", r.roll.size());
    if (!r.scale.empty()) out += strprintf(", scale %zu keys", r.scale.size());
    if (r.has_camera) out += strprintf(", camera yfov %s", format_number(r.camera.yfov).c_str());
    out += strprintf("\n");
    const BakedRail& baked = set.rails()[static_cast<std::size_t>(&r - file.rails.data())];  // every rail built
    out += strprintf("  motion from %s s for %s s (path length %s)\n", format_number(baked.start_time()).c_str(),
                format_number(baked.duration()).c_str(), format_number(baked.path().length()).c_str());
    for (std::size_t i = 0; i < r.markers.size(); ++i) {
      const RailMarker& m = r.markers[i];
      const std::string key = m.key     ? "key " + std::to_string(*m.key) + ", "
                              : m.ratio ? "ratio " + format_number(*m.ratio) + ", "
                                        : std::string();
      out += strprintf("  marker %zu \"%s\": %sdistance %s\n", i, printable_text(m.name).c_str(), key.c_str(),
                  format_number(marker_distance(baked, m)).c_str());
    }
    const std::vector<std::string> unsampled = unsampled_rail_fields(r);
    if (!unsampled.empty()) {
      std::string list;
      for (const std::string& f : unsampled) list += (list.empty() ? "" : ", ") + f;
      out += strprintf("  validated but not sampled yet by this build: %s\n", list.c_str());
    }
  }
  return out;
}

std::string to_json(const RailFile& file, const std::vector<BuiltPath>& built, const RailSet& set) {
  JsonOut j;
  j.begin_object().key("paths").begin_array();
  for (const BuiltPath& b : built) {
    const BakedPath& p = *b.path;
    j.begin_object();
    j.key("name").value(p.name()).key("kind").value(path_kind_name(p.kind())).key("closed").value(p.closed());
    j.key("segments").value(p.segment_count()).key("length").value(p.length());
    j.key("parameter").value(p.has_times() ? "time" : "global");
    j.key("arc_length").begin_object();
    j.key("subintervals").value(p.arc_length_table().subinterval_count());
    j.key("max_speed_error").value(p.arc_length_table().max_speed_error());
    j.key("tolerance").value(ArcLengthOptions{}.tolerance);
    j.key("bytes").value(p.arc_length_table().memory_bytes());
    j.end_object();
    j.key("knots").begin_array();
    for (double k : p.knots()) j.value(k);
    j.end_array();
    j.key("segment_lengths").begin_array();
    for (std::size_t i = 0; i < p.segment_count(); ++i) j.value(p.cumulative_lengths()[i + 1] - p.cumulative_lengths()[i]);
    j.end_array();
    j.key("joins").begin_array();
    for (const JoinContinuity& c : b.joins) {
      j.begin_object();
      j.key("knot").value(c.knot).key("c").value(c.c).key("g").value(c.g);
      j.key("parameter").value(continuity_parameter_name(c.parameter));
      j.key("position_gap").value(c.position_gap).key("tangent_ratio").value(c.tangent_ratio);
      j.key("tangent_angle").value(c.tangent_angle).key("derivative_jump").value(c.derivative_jump);
      j.key("second_derivative_jump").value(c.second_derivative_jump).key("curvature_jump").value(c.curvature_jump);
      j.end_object();
    }
    j.end_array().end_object();
  }
  j.end_array().key("rails").begin_array();
  for (const RawRail& r : file.rails) {
    j.begin_object();
    j.key("name").value(r.name).key("path").value(r.path);
    j.key("timing").value(timing_mode_name(r.timing.mode)).key("wrap").value(wrap_mode_name(r.wrap));
    j.key("orientation").value(orientation_mode_name(r.orientation.mode));
    const BakedRail& baked = set.rails()[static_cast<std::size_t>(&r - file.rails.data())];  // every rail built
    j.key("start").value(baked.start_time()).key("duration").value(baked.duration());
    j.key("roll_keys").value(r.roll.size()).key("scale_keys").value(r.scale.size()).key("camera").value(r.has_camera);
    j.key("markers").begin_array();
    for (const RailMarker& m : r.markers) {
      j.begin_object().key("name").value(m.name).key("distance").value(marker_distance(baked, m));
      if (m.key) j.key("key").value(*m.key);
      if (m.ratio) j.key("ratio").value(*m.ratio);
      j.end_object();
    }
    j.end_array();
    j.key("unsampled").begin_array();
    for (const std::string& f : unsampled_rail_fields(r)) j.value(f);
    j.end_array().end_object();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

}  // namespace

int run_inspect(const Argv& argv) {
  const Args args(argv, {"--tol", "--max-rail-segments", "--max-follow-work"}, {"--json"});
  if (args.positional().size() != 1) usage_error("expected one FILE");
  ContinuityOptions options;
  if (auto tol = args.value("--tol")) {
    const auto v = parse_number(*tol);
    if (!v || !(*v > 0.0) || !std::isfinite(*v)) usage_error("--tol must be a positive number");
    options.tolerance = *v;
  }
  const std::string& filename = args.positional()[0];
  if (is_gltf_filename(filename)) return inspect_gltf(args, filename);
  const BuildOptions budgets = build_budget_options(args);
  const RailFile file = load_rail_file(filename);
  doing(filename, "building rails");
  Result<RailSet> set = build_rail_set(file.paths, file.rails, budgets);
  if (!set) input_error(filename + ": " + set.status().to_string());
  // The paths the rails use are baked once, in the set (in file order); the others here.
  std::vector<BuiltPath> built;
  std::size_t next_used = 0;
  for (std::size_t i = 0; i < file.paths.size(); ++i) {
    std::shared_ptr<const BakedPath> path;
    const auto& used = set->paths();
    if (next_used < used.size() && used[next_used]->name() == file.paths[i].name) path = used[next_used++];
    if (!path) path = std::make_shared<const BakedPath>(bake_file_path(filename, file, i));
    BuiltPath b{&file.paths[i], std::move(path), {}};
    b.joins = analyze_continuity(*b.path, options);
    built.push_back(std::move(b));
  }
  if (args.has("--json")) {
    emit(std::nullopt, to_json(file, built, set.value()));
  } else {
    write_stdout(text_report(filename, file, built, set.value()));
  }
  return kExitOk;
}

}  // namespace pathrail::cli
