#include "link_loss.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "groundcell/error.hpp"

extern char** environ;

namespace groundcell::cli {

namespace {

std::string Iptables() {
  for (const char* p : {"/usr/sbin/iptables", "/sbin/iptables"}) {
    if (std::filesystem::exists(p)) return p;
  }
  throw Error("iptables is not installed (Debian package iptables)");
}

/** Runs the tool; its exit code, and what it wrote to stderr in `err`. */
int RunTool(const std::vector<std::string>& argv, std::string& err) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("pipe: cannot run " + argv.front());
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", 0, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv.front().c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    throw Error("cannot run " + argv.front());
  }
  std::array<char, 512> buf{};
  ssize_t n = 0;
  while ((n = ::read(fds[0], buf.data(), buf.size())) > 0) err.append(buf.data(), static_cast<size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

/** The rules' arguments after -A/-D CHAIN, one per direction. */
std::vector<std::pair<std::string, std::vector<std::string>>> Rules(double rate) {
  char p[32];
  std::snprintf(p, sizeof p, "%.6f", rate);
  const std::string tag = "groundcell-drop-" + std::to_string(::getpid());
  auto rule = [&](const char* dir) {
    return std::vector<std::string>{dir, "lo", "-p", "udp", "-m", "statistic", "--mode", "random",
                                    "--probability", p, "-m", "comment", "--comment", tag, "-j", "DROP"};
  };
  std::vector<std::string> in = rule("-i"), out = rule("-o");
  in.insert(in.begin(), "!");
  out.insert(out.begin(), "!");
  return {{"INPUT", in}, {"OUTPUT", out}};
}

}  // namespace

LinkLoss::~LinkLoss() {
  try {
    Clear();
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell: packet loss rules not removed: %s\n", e.what());
  }
}

void LinkLoss::Apply(double rate) {
  if (!(rate > 0 && rate < 1)) throw Error("a loss rate is between 0 and 1 (exclusive)");
  Clear();
  const std::string tool = Iptables();
  for (const auto& [chain, spec] : Rules(rate)) {
    std::vector<std::string> argv{tool, "-w", "-A", chain};
    argv.insert(argv.end(), spec.begin(), spec.end());
    std::string err;
    if (RunTool(argv, err) != 0) {
      applied_ = true;  // take out what went in
      rate_ = rate;
      Clear();
      throw Error("iptables -A " + chain + ": " + (err.empty() ? "failed" : err) + " (packet loss needs CAP_NET_ADMIN)");
    }
  }
  applied_ = true;
  rate_ = rate;
}

void LinkLoss::Clear() {
  if (!applied_) return;
  applied_ = false;
  const std::string tool = Iptables();
  std::string failures;
  for (const auto& [chain, spec] : Rules(rate_)) {
    std::vector<std::string> argv{tool, "-w", "-D", chain};
    argv.insert(argv.end(), spec.begin(), spec.end());
    std::string err;
    // a rule that was never added (Apply failed half-way) is not an error
    if (RunTool(argv, err) != 0 && err.find("does a matching rule exist") == std::string::npos &&
        err.find("Bad rule") == std::string::npos) {
      failures += (failures.empty() ? "" : "; ") + chain + ": " + err;
    }
  }
  if (!failures.empty()) throw Error("iptables -D " + failures);
}

}  // namespace groundcell::cli
