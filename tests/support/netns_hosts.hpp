// Hosts on one machine for the multi-host tests: network namespaces, each with one veth link to a
// bridge in a switch namespace of their own (addresses from the 198.51.100.0/24 documentation
// range; no traffic leaves the namespaces). Needs root. Everything is removed on destruction.
#pragma once

#include <string>
#include <vector>

namespace groundcell::testing {

class NetnsHosts {
 public:
  /** `count` hosts named <prefix><pid>h0.. with addresses 198.51.100.1..; `multicast`: a route for it. */
  NetnsHosts(const std::string& prefix, int count, bool multicast = true);
  ~NetnsHosts();
  NetnsHosts(const NetnsHosts&) = delete;
  NetnsHosts& operator=(const NetnsHosts&) = delete;

  /** Empty when the hosts could not be made; why in error(). */
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& Name(int host) const { return hosts_.at(static_cast<size_t>(host)); }
  std::string Address(int host) const { return "198.51.100." + std::to_string(host + 1); }
  /** argv run inside host `host`. */
  std::vector<std::string> In(int host, std::vector<std::string> argv) const;
  /**
   * Every host drops `rate` of the datagrams it receives on its link (iptables statistic), so each
   * datagram between two hosts is lost with that probability; 0 takes the rules out.
   */
  void SetLoss(double rate);
  /** No multicast in or out of any host (so only unicast discovery, e.g. a Discovery Server, finds peers). */
  void BlockMulticast();

  static std::string Ip();

 private:
  bool Step(std::vector<std::string> argv);

  std::string switch_;
  std::vector<std::string> hosts_;
  std::string error_;
};

}  // namespace groundcell::testing
