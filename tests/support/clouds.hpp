// Clouds for bad-input tests, written byte by byte (no PCL in the tests that use them).
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace groundcell::testing {

/** An organised w x h binary PCD (x y z float32, rgba packed) whose every point has z = NaN. */
inline std::string AllNanCloud(int w = 640, int h = 480) {
  std::string pcd = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH " +
                    std::to_string(w) + "\nHEIGHT " + std::to_string(h) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
                    std::to_string(w * h) + "\nDATA binary\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const uint32_t grey = 0xFF808080U;
  for (int i = 0; i < w * h; ++i) {
    for (int k = 0; k < 3; ++k) pcd.append(reinterpret_cast<const char*>(&nan), 4);
    pcd.append(reinterpret_cast<const char*>(&grey), 4);
  }
  return pcd;
}

}  // namespace groundcell::testing
