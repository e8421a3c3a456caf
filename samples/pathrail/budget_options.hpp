// The build budgets a user may raise on the command line (--max-rail-segments N,
// --max-follow-work N): BuildOptions' budgets, for the verbs that build rails. A refusal by a
// budget depends on the file (exit 1); only a malformed value typed here is a usage error (exit 2).
#pragma once

#include "cli_common.hpp"
#include "pathrail/path/path_builder.hpp"

namespace pathrail::cli {

/// The value flags build_budget_options() reads, for a verb's Args.
inline const char* const kBudgetFlags[] = {"--max-rail-segments", "--max-follow-work"};

/// BuildOptions with the defaults, or the budgets given on the command line (non-negative
/// integers; usage error otherwise).
BuildOptions build_budget_options(const Args& args);

}  // namespace pathrail::cli
