// The ledger process: subscribes to every topic of the mesh and records every record, as the
// CDR bytes it received, into the run's MCAP recording (run_dir/ledger.mcap; --param path=...).
// Heartbeats and benchmark traffic are left out unless --param heartbeats=true. What it holds in
// memory (the open chunk) goes to the file within a second; on stop it closes the file.
#pragma once

#include <chrono>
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
  /** The longest a received record stays in memory before it is written to the file. */
  static constexpr int64_t kFlushAgeNs = 1'000'000'000;

  explicit Ledger(ServiceContext& ctx);
  ~Ledger() override;

  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(200); }
  void Tick() override;

 private:
  ServiceContext& ctx_;
  LedgerCore core_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::ledger
