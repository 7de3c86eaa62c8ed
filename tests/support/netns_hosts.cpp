#include "netns_hosts.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "process.hpp"

namespace groundcell::testing {

using namespace std::chrono_literals;

std::string NetnsHosts::Ip() { return std::filesystem::exists("/usr/sbin/ip") ? "/usr/sbin/ip" : "/sbin/ip"; }

bool NetnsHosts::Step(std::vector<std::string> argv) {
  if (!error_.empty()) return false;
  const auto r = Run(argv, {}, 10s);
  if (r.exit_code != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    error_ = cmd + ": " + r.err;
  }
  return error_.empty();
}

NetnsHosts::NetnsHosts(const std::string& prefix, int count, bool multicast) {
  const std::string id = prefix + std::to_string(::getpid() % 100000);
  switch_ = id + "sw";
  const std::string ip = Ip();
  Step({ip, "netns", "add", switch_});
  Step({ip, "-n", switch_, "link", "add", "br0", "type", "bridge"});
  Step({ip, "-n", switch_, "link", "set", "br0", "up"});
  for (int h = 0; h < count; ++h) {
    const std::string name = id + "h" + std::to_string(h);
    const std::string port = id + "p" + std::to_string(h);
    Step({ip, "netns", "add", name});
    if (!error_.empty()) break;
    hosts_.push_back(name);
    Step({ip, "link", "add", name, "type", "veth", "peer", "name", port});
    Step({ip, "link", "set", name, "netns", name});
    Step({ip, "link", "set", port, "netns", switch_});
    Step({ip, "-n", switch_, "link", "set", port, "master", "br0"});
    Step({ip, "-n", switch_, "link", "set", port, "up"});
    Step({ip, "-n", name, "addr", "add", Address(h) + "/24", "dev", name});
    Step({ip, "-n", name, "link", "set", name, "up"});
    Step({ip, "-n", name, "link", "set", "lo", "up"});
    if (multicast) Step({ip, "-n", name, "route", "add", "224.0.0.0/4", "dev", name});
  }
}

NetnsHosts::~NetnsHosts() {
  for (const std::string& h : hosts_) Run({Ip(), "netns", "del", h}, {}, 10s);
  if (!switch_.empty()) Run({Ip(), "netns", "del", switch_}, {}, 10s);
}

std::vector<std::string> NetnsHosts::In(int host, std::vector<std::string> argv) const {
  argv.insert(argv.begin(), {Ip(), "netns", "exec", Name(host)});
  return argv;
}

void NetnsHosts::BlockMulticast() {
  for (size_t h = 0; h < hosts_.size(); ++h) {
    // its own chains, so SetLoss (which flushes INPUT) leaves them in place
    Step(In(static_cast<int>(h), {"iptables", "-w", "-A", "OUTPUT", "-d", "224.0.0.0/4", "-j", "DROP"}));
    Step(In(static_cast<int>(h), {"iptables", "-w", "-t", "raw", "-A", "PREROUTING", "-d", "224.0.0.0/4", "-j", "DROP"}));
  }
}

void NetnsHosts::SetLoss(double rate) {
  char p[32];
  std::snprintf(p, sizeof p, "%.4f", rate);
  for (size_t h = 0; h < hosts_.size(); ++h) {
    const auto flush = Run(In(static_cast<int>(h), {"iptables", "-w", "-F", "INPUT"}), {}, 10s);
    if (flush.exit_code != 0) error_ = "iptables -F INPUT in " + hosts_[h] + ": " + flush.err;
    if (rate <= 0) continue;
    Step(In(static_cast<int>(h), {"iptables", "-w", "-A", "INPUT", "-i", hosts_[h], "-m", "statistic", "--mode",
                                  "random", "--probability", p, "-j", "DROP"}));
  }
}

}  // namespace groundcell::testing
