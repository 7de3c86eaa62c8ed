// Whole-file writes that never leave a half-written file behind.
#pragma once

#include <string>
#include <string_view>

namespace groundcell {

/**
 * Writes `content` to `path` through a temporary file in the same directory and a rename; with
 * `mode` (e.g. 0600), the file has exactly that mode before it appears under its name.
 */
void WriteFileAtomic(const std::string& path, std::string_view content, unsigned mode = 0);

}  // namespace groundcell
