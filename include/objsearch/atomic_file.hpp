#pragma once
// Files written whole or not at all.
#include <string>

namespace objsearch {

/// Writes `text` to a temporary file beside `path`, syncs it, and renames it
/// into place: after a failure or a crash the file is the old one or the
/// new one, never half of either. Throws Error naming `path` and the cause.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace objsearch
