// The controller stub's logic without DDS (issue "Approval, simulated execution and independent
// evaluation", item 3). Never a driver: it admits only a Sent whose lineage shows every gate,
// approval included, whose hashes, chain and path are those of the approved projection, and whose
// every skill is in the allowlisted library and has a simulation here; then it executes the chain
// in simulation, step by step (simulation.hpp).
#pragma once

#include <string>

#include "gc_records_fast.hpp"
#include "groundcell/signed_lineage.hpp"
#include "skill_library.hpp"

namespace groundcell::controller {

/** The skills this stub can simulate, by name; a skill outside this table is never called. */
bool Simulates(const std::string& skill_name);

/**
 * Why `sent` may not be executed, or "" when it may. `projected`: the projection it names, as
 * this stub received it on gc/projected (nullptr: never seen). `library`: the allowlisted skills.
 * `authority`: checks the Sent's lineage (signed on a secure mesh, signed_lineage.hpp).
 */
std::string Refusal(const groundcell::Sent& sent, const groundcell::Projected* projected,
                    const skills::SkillLibrary& library, const LineageAuthority& authority);

}  // namespace groundcell::controller
