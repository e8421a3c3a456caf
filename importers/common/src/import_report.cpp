// ImportReport (import.hpp).
#include <string>

#include "pathrail/core/printable.hpp"
#include "pathrail/import.hpp"

namespace pathrail {

void ImportReport::warn(const std::string& location, const std::string& message) {
  // One printable line, as Status messages are: names from the file may hold control characters.
  warnings.push_back(printable_text(location.empty() ? message : location + ": " + message));
}

}  // namespace pathrail
