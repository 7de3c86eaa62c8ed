#include "groundcell/bus.hpp"

#include "groundcell/error.hpp"

namespace groundcell {

bool RawWriter::WriteStamped(const void* sample, int64_t source_wall_ns) {
  (void)sample;
  (void)source_wall_ns;
  throw Error("this bus cannot publish a record with a source timestamp of its own (only the Fast DDS bus can)");
}

}  // namespace groundcell
