#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#ifndef GC_BIN_DIR
#error "GC_BIN_DIR must be defined by the build"
#endif

namespace groundcell::testing {

namespace {

pid_t Spawn(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env, int out_fd,
            int err_fd) {
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    const int nul = ::open("/dev/null", O_RDONLY);
    ::dup2(nul, 0);
    if (out_fd >= 0) ::dup2(out_fd, 1);
    if (err_fd >= 0) ::dup2(err_fd, 2);
    ::execv(cargv[0], cargv.data());
    std::fprintf(stderr, "exec %s: %s\n", cargv[0], std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

std::string Slurp(int fd) {
  std::string s;
  char buf[4096];
  ssize_t n;
  ::lseek(fd, 0, SEEK_SET);
  while ((n = ::read(fd, buf, sizeof buf)) > 0) s.append(buf, static_cast<size_t>(n));
  return s;
}

int DecodeStatus(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace

std::string Bin(const std::string& name) { return std::string(GC_BIN_DIR) + "/" + name; }

CommandResult Run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                  std::chrono::milliseconds timeout) {
  char out_tmpl[] = "/tmp/gc-test-outXXXXXX";
  char err_tmpl[] = "/tmp/gc-test-errXXXXXX";
  const int out = ::mkstemp(out_tmpl);
  const int err = ::mkstemp(err_tmpl);
  ::unlink(out_tmpl);
  ::unlink(err_tmpl);
  const pid_t pid = Spawn(argv, env, out, err);
  const auto end = std::chrono::steady_clock::now() + timeout;
  CommandResult r;
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) {
      r.exit_code = DecodeStatus(status);
      break;
    }
    if (std::chrono::steady_clock::now() > end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.exit_code = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.out = Slurp(out);
  r.err = Slurp(err);
  ::close(out);
  ::close(err);
  return r;
}

Background::Background(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = Spawn(argv, env, fds[1], -1);
  ::close(fds[1]);
  out_fd_ = fds[0];
}

Background::~Background() {
  if (!exited_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
}

bool Background::ReadLine(std::string& line, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return true;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{out_fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buf[4096];
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n <= 0) return false;
    buffer_.append(buf, static_cast<size_t>(n));
  }
}

int Background::Wait(std::chrono::milliseconds timeout) {
  if (exited_) return code_;
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      code_ = DecodeStatus(status);
      return code_;
    }
    if (std::chrono::steady_clock::now() > end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string LogTails(const std::string& run_dir, size_t lines) {
  std::set<std::filesystem::path> logs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(run_dir) / "logs", ec)) {
    if (e.path().extension() == ".log") logs.insert(e.path());
  }
  std::string out;
  for (const auto& path : logs) {
    std::ifstream in(path);
    std::deque<std::string> tail;
    for (std::string line; std::getline(in, line);) {
      tail.push_back(line);
      if (tail.size() > lines) tail.pop_front();
    }
    out += "---- " + path.filename().string() + "\n";
    for (const auto& line : tail) out += line + "\n";
  }
  return out.empty() ? "(no logs under " + run_dir + "/logs)\n" : out;
}

std::string LogTimeline(const std::string& run_dir, size_t lines) {
  std::vector<std::string> merged;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(run_dir) / "logs", ec)) {
    if (e.path().extension() != ".log") continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      const bool chatter = line.find("\"msg\":\"participant ") != std::string::npos ||
                           line.find("\"msg\":\"input gc/") != std::string::npos ||
                           line.find("\"msg\":\"output gc/") != std::string::npos;
      if (!chatter) merged.push_back(line);
    }
  }
  // each line begins {"ts":"<ISO 8601 UTC>": sorted as text, they are in time order
  std::stable_sort(merged.begin(), merged.end());
  const size_t from = merged.size() > lines ? merged.size() - lines : 0;
  std::string out = "---- timeline of " + run_dir + "/logs (discovery left out)\n";
  for (size_t i = from; i < merged.size(); ++i) out += merged[i] + "\n";
  return out;
}

std::vector<std::string> ShmEntries() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) out.push_back(e.path().filename().string());
  return out;
}

std::string ExeOf(pid_t pid) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/" + std::to_string(pid) + "/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace groundcell::testing
