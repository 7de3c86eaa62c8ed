// Packet loss on this host's links (docs/faults.md, `drop`): iptables `statistic` rules that drop
// a share of the UDP datagrams this network namespace sends and receives on every interface but
// loopback, so the services on this host and those on other hosts lose records to each other
// while this host's own traffic stays whole. Needs CAP_NET_ADMIN (root, or a namespace of its
// own); each rule carries a comment naming this process, and is removed when it ends.
#pragma once

#include <string>

namespace groundcell::cli {

class LinkLoss {
 public:
  LinkLoss() = default;
  /** Removes the rules if they are still in place. */
  ~LinkLoss();
  LinkLoss(const LinkLoss&) = delete;
  LinkLoss& operator=(const LinkLoss&) = delete;

  /** Drops `rate` (0..1, exclusive) of the datagrams in and out; Error naming the tool's complaint. */
  void Apply(double rate);
  /** Takes the rules out again (no-op when none are in place). */
  void Clear();
  bool applied() const { return applied_; }

 private:
  bool applied_ = false;
  double rate_ = 0;
};

}  // namespace groundcell::cli
