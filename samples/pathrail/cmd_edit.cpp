// pathrail edit FILE [--path NAME] (--move K X,Y,Z | --insert K X,Y,Z | --remove K | --insert-at D)...
//               [--stats] [--max-work N] -o OUT
// Edits one path through PathEditor (each edit re-bakes only the segments it touches) and writes
// the file with the edited path; rails whose keys or markers sit at knots follow their knots.
#include <cstdio>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "drawing_support.hpp"
#include "pathrail/tools/path_editor.hpp"

namespace pathrail::cli {

namespace {

// The default of `edit --max-work`: edits x (the path's points + 1), about a second of shifting.
constexpr double kDefaultMaxEditWork = 1073741824.0;

struct EditStep {
  std::string flag;  // --move, --insert, --remove, --insert-at
  std::string text;  // as given, for messages
  std::size_t index = 0;
  glm::dvec3 point{0.0};
  double distance = 0.0;
};

glm::dvec3 parse_point(const std::string& text, const std::string& flag) {
  const std::vector<double> v = parse_number_list(text, flag);
  if (v.size() != 2 && v.size() != 3) usage_error(flag + ": expected X,Y or X,Y,Z, got '" + text + "'");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

std::size_t parse_index(const std::string& text, const std::string& flag) {
  return static_cast<std::size_t>(parse_count(text, flag));
}

// The knots an insert or remove at point (or Bézier anchor) index `at` shifts: old knot -> new.
void shift_knots(std::vector<std::size_t>* knots, std::size_t at, bool insert) {
  for (std::size_t& k : *knots) {
    if (k == kRemovedKnot) continue;
    if (insert && k >= at) ++k;
    else if (!insert && k == at) k = kRemovedKnot;  // gone: rails keyed there drop
    else if (!insert && k > at) --k;
  }
}

}  // namespace

int run_edit(const Argv& argv) {
  std::string filename;
  std::optional<std::string> path_name, output;
  std::vector<EditStep> steps;
  bool stats = false;
  // Each edit costs up to the path's size (the knot map and the point list shift): edits x points.
  double max_work = kDefaultMaxEditWork;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    const auto next = [&](const char* what) -> const std::string& {
      if (i + 1 >= argv.size()) usage_error(a + " needs " + what);
      return argv[++i];
    };
    if (a == "--help" || a == "-h") return print_usage("edit", false);
    if (a == "--path") path_name = next("a path NAME");
    else if (a == "-o") output = next("an OUT file");
    else if (a == "--stats") stats = true;
    else if (a == "--max-work") max_work = static_cast<double>(parse_count(next("a count N"), a));
    else if (a == "--move" || a == "--insert") {
      EditStep s;
      s.flag = a;
      s.index = parse_index(next("K X,Y,Z"), a);
      const std::string& p = next("X,Y,Z after K");
      s.point = parse_point(p, a);
      s.text = a + " " + argv[i - 1] + " " + p;
      steps.push_back(s);
    } else if (a == "--remove") {
      EditStep s;
      s.flag = a;
      s.text = a + " " + next("K");
      s.index = parse_index(argv[i], a);
      steps.push_back(s);
    } else if (a == "--insert-at") {
      EditStep s;
      s.flag = a;
      s.text = a + " " + next("a distance D");
      const std::optional<double> d = parse_number(argv[i]);
      if (!d) usage_error("--insert-at: '" + argv[i] + "' is not a number");
      s.distance = *d;
      steps.push_back(s);
    } else if (!a.empty() && a[0] == '-') {
      usage_error("unknown option " + a);
    } else if (filename.empty()) {
      filename = a;
    } else {
      usage_error("expected one FILE");
    }
  }
  if (filename.empty()) usage_error("expected one FILE");
  if (steps.empty()) usage_error("give at least one --move, --insert, --remove or --insert-at");
  if (!output) usage_error("-o OUT is required");

  const RailFile file = load_rail_file(filename);
  const RawPath& selected = select_path(file, filename, path_name);
  std::size_t path_index = 0;
  while (&file.paths[path_index] != &selected) ++path_index;
  const std::string where = filename + ": /paths/" + std::to_string(path_index);
  const double work = static_cast<double>(steps.size()) * static_cast<double>(selected.points.size() + 1);
  if (work > max_work)
    input_error(where + ": " + std::to_string(steps.size()) + " edits x " + std::to_string(selected.points.size() + 1) +
                " (the path's points + 1) = " + std::to_string(static_cast<long long>(work)) +
                ", more than the budget of " + std::to_string(static_cast<long long>(max_work)) + " (--max-work)");
  Result<PathEditor> made = PathEditor::create(selected);
  if (!made) input_error(where + "/" + made.status().to_string());
  PathEditor& editor = *made;
  std::vector<std::size_t> knots(selected.knot_count());
  for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = k;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const EditStep& s = steps[n];
    Status st;
    if (s.flag == "--move") {
      st = editor.move_point(s.index, s.point);
    } else if (s.flag == "--insert") {
      st = editor.insert_point(s.index, s.point);
      if (st) shift_knots(&knots, s.index, true);
    } else if (s.flag == "--remove") {
      st = editor.remove_point(s.index);
      if (st) shift_knots(&knots, s.index, false);
    } else {
      const std::size_t before = editor.path()->segment_count();
      const SegmentLocation at = editor.path()->locate_distance_exact(s.distance);
      st = editor.insert_at_distance(s.distance);
      if (st && editor.path()->segment_count() > before) shift_knots(&knots, at.segment + 1, true);
    }
    if (!st) input_error(where + ": " + s.text + ": " + st.message());
    if (stats)
      print_error_line(where + ": " + s.text + ": re-baked " + std::to_string(editor.last_rebaked_segments()) + " of " +
                       std::to_string(editor.path()->segment_count()) + " segments");
  }
  std::vector<RawPath> paths = file.paths;
  paths[path_index] = editor.raw();
  const KnotMaps maps{{selected.name, knots}};
  const BakedPaths baked{{selected.name, editor.path()}};
  const RailFile result = with_surviving_rails(file, std::move(paths), filename, "edit", &maps, &baked);
  Result<std::string> text = write_rail_json(result);
  if (!text) input_error(filename + ": " + text.status().to_string());
  emit(output, text.value());
  return kExitOk;
}

}  // namespace pathrail::cli
