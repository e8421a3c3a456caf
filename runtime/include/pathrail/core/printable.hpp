// Text from input made safe to print in a one-line message: names taken from files (paths, rails,
// markers, glTF nodes and animations, file names) may hold newlines, escape sequences or bytes that
// are not UTF-8, which would split an error over lines or drive the terminal that shows it.
#pragma once

#include <string>
#include <string_view>

namespace pathrail {

/// `text` with every control character escaped: C0 controls and DEL as `\n`, `\r`, `\t` or `\xNN`
/// (ESC is `\x1b`), C1 controls (U+0080..U+009F, which some terminals obey) as `\u0080`..`\u009f`,
/// and each byte that is not part of valid UTF-8 as `\xNN`. Valid UTF-8 otherwise stays as it is;
/// a backslash is not doubled (messages quote JSON text). Text with nothing to escape is returned
/// unchanged, so applying it twice changes nothing.
std::string printable_text(std::string_view text);

/// Whether printable_text(text) == text.
bool is_printable_text(std::string_view text) noexcept;

}  // namespace pathrail
