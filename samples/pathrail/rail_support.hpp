// Which rail fields this build samples. The rail file is read and validated in full; fields whose
// sampling has not landed yet are listed by `inspect`, never silently ignored.
#pragma once

#include <string>
#include <vector>

#include "pathrail/rail/raw_rail.hpp"

namespace pathrail::cli {

/// Names of the rail's fields that are validated but not sampled by this build (e.g. "roll").
std::vector<std::string> unsampled_rail_fields(const RawRail& rail);

}  // namespace pathrail::cli
