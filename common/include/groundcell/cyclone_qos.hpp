// Cyclone DDS QoS from the same named profiles Fast DDS uses, so both vendors agree.
#pragma once

#include <dds/dds.h>

#include "groundcell/qos.hpp"

namespace groundcell {

/** A new dds_qos_t for `profile` (caller frees with dds_delete_qos). */
dds_qos_t* ToCycloneQos(const QosProfile& profile);

}  // namespace groundcell
