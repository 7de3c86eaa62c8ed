// A test's own participant on a mesh that `groundcell up` started: DDS Security with an identity
// of the cell's PKI (the default one, .groundcell/pki/CELL in the source tree), as every
// participant of a secure mesh must be. A test that plays a rogue with valid credentials picks
// the identity whose key it is meant to hold.
#pragma once

#include <string>

#include "groundcell/fastdds_bus.hpp"
#include "groundcell/qos.hpp"

namespace groundcell::testing {

/** The cell's default PKI directory, as `groundcell up` makes it (cli/pki_command.cpp). */
inline std::string DefaultPki(const std::string& cell_id = "default") {
  return SourceRoot() + "/.groundcell/pki/" + cell_id;
}

/** Options for participant `name` on `domain`, authenticated as `identity` of the default PKI. */
inline FastDdsBusOptions SecureBus(int domain, const std::string& name, const std::string& identity = "cli") {
  FastDdsBusOptions o{domain, DefaultQosFile(), "groundcell.participant", name};
  o.security = {DefaultPki(), identity};
  return o;
}

}  // namespace groundcell::testing
