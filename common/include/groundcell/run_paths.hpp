// Where a mesh keeps its state: the DDS domain and the run directory (supervisor state, logs,
// ledger). Several meshes can run on one machine on different domains.
#pragma once

#include <string>

namespace groundcell {

/** GROUNDCELL_DOMAIN, else 0. Throws Error when the variable is not a domain ID (0..232). */
int DefaultDomain();
/** GROUNDCELL_RUN_DIR, else /tmp/groundcell-<uid>/domain-<domain>. */
std::string DefaultRunDir(int domain);

}  // namespace groundcell
