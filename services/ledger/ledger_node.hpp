// The ledger process: subscribes to every topic of the mesh and records every record.
// Heartbeats and benchmark traffic are left out unless --param heartbeats=true.
#pragma once

#include <vector>

#include "groundcell/service.hpp"
#include "ledger_core.hpp"

namespace groundcell::ledger {

class Ledger : public Service {
 public:
  static constexpr const char* kName = "ledger";
  static constexpr Stage kStage = STAGE_NONE;
  /** It records every record, also one that reaches it past its lifespan. */
  static constexpr bool kObserver = true;

  explicit Ledger(ServiceContext& ctx);
  ~Ledger() override;

 private:
  ServiceContext& ctx_;
  LedgerCore core_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::ledger
