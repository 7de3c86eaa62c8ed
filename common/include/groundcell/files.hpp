// Whole-file writes that never leave a half-written file behind.
#pragma once

#include <string>
#include <string_view>

namespace groundcell {

/** Writes `content` to `path` through a temporary file in the same directory and a rename. */
void WriteFileAtomic(const std::string& path, std::string_view content);

}  // namespace groundcell
