// What a verb is doing, and with which file, for the one message that running out of memory
// gives: "pathrail sample: rails.json: out of memory while building rails". main catches
// std::bad_alloc around every verb; the verbs name their steps as they start them.
#pragma once

#include <string>

namespace pathrail::cli {

/// Records the step now starting: `file` (a file name, or "standard output") and `what` ("reading
/// the rail file", "building rails", ...). The last call wins; nothing to undo.
void doing(const std::string& file, const char* what);

/// The message for std::bad_alloc in `verb`: "pathrail VERB: FILE: out of memory while WHAT", or
/// "pathrail VERB: out of memory" before any step was named.
std::string out_of_memory_message(const std::string& verb);

}  // namespace pathrail::cli
