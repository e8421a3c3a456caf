// ImportReport (import.hpp).
#include <string>

#include "pathrail/import.hpp"

namespace pathrail {

void ImportReport::warn(const std::string& location, const std::string& message) {
  warnings.push_back(location.empty() ? message : location + ": " + message);
}

}  // namespace pathrail
