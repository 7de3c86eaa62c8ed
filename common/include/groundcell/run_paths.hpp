// Where a mesh keeps its state: the DDS domain and the run directory (supervisor state, logs,
// ledger). Several meshes can run on one machine on different domains.
#pragma once

#include <string>

namespace groundcell {

/** GROUNDCELL_DOMAIN, else 0. Throws Error when the variable is not a domain ID (0..232). */
int DefaultDomain();
/** GROUNDCELL_RUN_DIR, else /tmp/groundcell-<uid>/domain-<domain>. */
std::string DefaultRunDir(int domain);

/** Where services keep what must survive their restarts: <run_dir>/state (cleared when a mesh comes up). */
std::string ServiceStateDir(const std::string& run_dir);
/** The answered-inputs journal of `service` (AnsweredJournal): <run_dir>/state/<service>.answered. */
std::string AnsweredJournalFile(const std::string& run_dir, const std::string& service);

}  // namespace groundcell
