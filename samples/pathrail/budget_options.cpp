#include "budget_options.hpp"

namespace pathrail::cli {

BuildOptions build_budget_options(const Args& args) {
  BuildOptions options;
  if (auto v = args.value("--max-rail-segments"))
    options.max_rail_segments = static_cast<std::size_t>(parse_count(*v, "--max-rail-segments"));
  if (auto v = args.value("--max-follow-work"))
    options.max_follow_work = static_cast<double>(parse_count(*v, "--max-follow-work"));
  return options;
}

}  // namespace pathrail::cli
