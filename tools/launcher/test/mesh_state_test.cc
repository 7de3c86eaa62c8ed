#include "mesh_state.hpp"

#include <fcntl.h>
#include <signal.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "groundcell/error.hpp"
#include "supervisor.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::launcher {
namespace {

namespace fs = std::filesystem;

class TempDirTest : public ::testing::Test {
 protected:
  void Touch(const std::string& name) { scratch_.Write(name, "x"); }
  bool Exists(const std::string& name) const { return fs::exists(dir_ + "/" + name); }

  testing::ScratchDir scratch_{"gc_mesh_state_test_"};
  const std::string dir_ = scratch_.path();
};

using MeshStateTest = TempDirTest;

MeshState SampleState(const std::string& run_dir) {
  MeshState s;
  s.supervisor_pid = 4321;
  s.domain = 17;
  s.manifest = "/work/deploy/cell.yaml";
  s.cell = "cells/demo.yaml";
  s.run_dir = run_dir;
  s.started_wall_ns = 1700000000123456789LL;
  s.updated_wall_ns = 1700000001987654321LL;
  s.phase = "up";
  s.message = "all \"good\"\nreally";
  ServiceRuntime a;
  a.name = "watchdog";
  a.exec = "/bin/gc-watchdog";
  a.pid = 100;
  a.started_wall_ns = 1700000000200000000LL;
  a.restarts = 2;
  a.state = "running";
  a.last_exit = "signal 9";
  a.last_heartbeat_wall_ns = 1700000001900000000LL;
  a.heartbeat_pid = 100;
  ServiceRuntime b;
  b.name = "ledger";
  b.exec = "/bin/gc-ledger";
  b.state = "failed";
  b.last_exit = "exit 1";
  s.services = {a, b};
  return s;
}

TEST_F(MeshStateTest, RoundTrip) {
  const MeshState in = SampleState(dir_);
  WriteMeshState(in);
  EXPECT_EQ(StateFile(dir_), dir_ + "/mesh.json");
  EXPECT_TRUE(fs::exists(StateFile(dir_)));
  EXPECT_FALSE(fs::exists(StateFile(dir_) + ".tmp"));
  const auto out = ReadMeshState(dir_);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->supervisor_pid, 4321);
  EXPECT_EQ(out->domain, 17);
  EXPECT_EQ(out->manifest, in.manifest);
  EXPECT_EQ(out->cell, in.cell);
  EXPECT_EQ(out->run_dir, dir_);
  EXPECT_EQ(out->started_wall_ns, in.started_wall_ns);
  EXPECT_EQ(out->updated_wall_ns, in.updated_wall_ns);
  EXPECT_EQ(out->phase, "up");
  EXPECT_EQ(out->message, in.message);
  ASSERT_EQ(out->services.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const ServiceRuntime& w = in.services[i];
    const ServiceRuntime& g = out->services[i];
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.exec, w.exec);
    EXPECT_EQ(g.pid, w.pid);
    EXPECT_EQ(g.started_wall_ns, w.started_wall_ns);
    EXPECT_EQ(g.restarts, w.restarts);
    EXPECT_EQ(g.state, w.state);
    EXPECT_EQ(g.last_exit, w.last_exit);
    EXPECT_EQ(g.last_heartbeat_wall_ns, w.last_heartbeat_wall_ns);
    EXPECT_EQ(g.heartbeat_pid, w.heartbeat_pid);
  }
}

TEST_F(MeshStateTest, OverwriteKeepsTheLatest) {
  MeshState s = SampleState(dir_);
  WriteMeshState(s);
  s.phase = "stopped";
  s.services.clear();
  WriteMeshState(s);
  const auto out = ReadMeshState(dir_);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->phase, "stopped");
  EXPECT_TRUE(out->services.empty());
}

TEST_F(MeshStateTest, EmptyDirIsNullopt) { EXPECT_FALSE(ReadMeshState(dir_).has_value()); }

TEST_F(MeshStateTest, CorruptedFileIsError) {
  std::ofstream(StateFile(dir_)) << "{\"supervisor_pid\": 1, \"domain\":";
  EXPECT_THROW(ReadMeshState(dir_), Error);
  std::ofstream(StateFile(dir_), std::ios::trunc) << "{\"supervisor_pid\": \"one\"}";
  EXPECT_THROW(ReadMeshState(dir_), Error);
  std::ofstream(StateFile(dir_), std::ios::trunc) << "{}";
  try {
    ReadMeshState(dir_);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(StateFile(dir_)), std::string::npos) << e.what();
  }
}

TEST_F(MeshStateTest, WriteToMissingDirIsError) {
  MeshState s = SampleState(dir_ + "/no/such/dir");
  EXPECT_THROW(WriteMeshState(s), Error);
}

TEST(ProcessAlive, SelfAndInvalid) {
  EXPECT_TRUE(ProcessAlive(::getpid()));
  EXPECT_FALSE(ProcessAlive(0));
  EXPECT_FALSE(ProcessAlive(-1));
}

TEST(ProcessStopped, TellsAStoppedProcessFromARunningOne) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    for (;;) ::pause();
  }
  EXPECT_FALSE(ProcessStopped(pid));  // sleeping in pause(): running, not stopped
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  bool stopped = false;
  for (int i = 0; i < 200 && !stopped; ++i) {
    stopped = ProcessStopped(pid);
    if (!stopped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(stopped);
  ASSERT_EQ(::kill(pid, SIGCONT), 0);
  bool resumed = false;
  for (int i = 0; i < 200 && !resumed; ++i) {
    resumed = !ProcessStopped(pid);
    if (!resumed) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(resumed);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_FALSE(ProcessStopped(pid));
  EXPECT_FALSE(ProcessStopped(0));
}

TEST(ProcessAlive, ReapedChild) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) ::_exit(0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_FALSE(ProcessAlive(pid));
}

bool IsZombie(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z';
}

TEST(ProcessAlive, UnreapedZombieChild) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) ::_exit(0);
  for (int i = 0; i < 500 && !IsZombie(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(IsZombie(pid)) << "child did not become a zombie";
  EXPECT_FALSE(ProcessAlive(pid));
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
}

TEST(ProcessAlive, RunningChild) {
  int pipefd[2];
  ASSERT_EQ(::pipe(pipefd), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(pipefd[1]);
    char c;
    while (::read(pipefd[0], &c, 1) > 0) {
    }
    ::_exit(0);
  }
  ::close(pipefd[0]);
  EXPECT_TRUE(ProcessAlive(pid));
  ::close(pipefd[1]);  // the child exits at EOF
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_FALSE(ProcessAlive(pid));
}

using CleanSharedMemoryTest = TempDirTest;

TEST_F(CleanSharedMemoryTest, RemovesWhatNoOneHolds) {
  // a dead segment: unlocked lock file
  Touch("fastrtps_aaaaaaaaaaaaaaaa");
  Touch("fastrtps_aaaaaaaaaaaaaaaa_el");
  Touch("sem.fastrtps_aaaaaaaaaaaaaaaa_mutex");
  // a live segment: its lock file is flock()ed by an fd we keep open
  Touch("fastrtps_bbbbbbbbbbbbbbbb");
  Touch("fastrtps_bbbbbbbbbbbbbbbb_el");
  const int fd = ::open((dir_ + "/fastrtps_bbbbbbbbbbbbbbbb_el").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  // a port without any lock file
  Touch("fastrtps_port7411");
  Touch("sem.fastrtps_port7411_mutex");
  // not Fast DDS's
  Touch("unrelated_file");
  Touch("sem.other_mutex");

  EXPECT_EQ(CleanSharedMemory(dir_), 5);
  EXPECT_FALSE(Exists("fastrtps_aaaaaaaaaaaaaaaa"));
  EXPECT_FALSE(Exists("fastrtps_aaaaaaaaaaaaaaaa_el"));
  EXPECT_FALSE(Exists("sem.fastrtps_aaaaaaaaaaaaaaaa_mutex"));
  EXPECT_TRUE(Exists("fastrtps_bbbbbbbbbbbbbbbb"));
  EXPECT_TRUE(Exists("fastrtps_bbbbbbbbbbbbbbbb_el"));
  EXPECT_FALSE(Exists("fastrtps_port7411"));
  EXPECT_FALSE(Exists("sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(Exists("unrelated_file"));
  EXPECT_TRUE(Exists("sem.other_mutex"));

  // nothing more to do while the lock is held; once released the segment goes too
  EXPECT_EQ(CleanSharedMemory(dir_), 0);
  ::close(fd);
  EXPECT_EQ(CleanSharedMemory(dir_), 2);
  EXPECT_FALSE(Exists("fastrtps_bbbbbbbbbbbbbbbb"));
  EXPECT_FALSE(Exists("fastrtps_bbbbbbbbbbbbbbbb_el"));
  EXPECT_TRUE(Exists("unrelated_file"));
}

TEST_F(CleanSharedMemoryTest, PortsWithLocks) {
  // a live port opened exclusively
  Touch("fastrtps_port7412");
  Touch("fastrtps_port7412_el");
  Touch("sem.fastrtps_port7412_mutex");
  const int ex = ::open((dir_ + "/fastrtps_port7412_el").c_str(), O_RDWR);
  ASSERT_GE(ex, 0);
  ASSERT_EQ(::flock(ex, LOCK_EX | LOCK_NB), 0);
  // a live port opened shared: its listeners hold shared locks on "_sl"
  Touch("fastrtps_port7413");
  Touch("fastrtps_port7413_sl");
  Touch("sem.fastrtps_port7413_mutex");
  const int sh = ::open((dir_ + "/fastrtps_port7413_sl").c_str(), O_RDWR);
  ASSERT_GE(sh, 0);
  ASSERT_EQ(::flock(sh, LOCK_SH | LOCK_NB), 0);
  // a dead port opened shared
  Touch("fastrtps_port7414");
  Touch("fastrtps_port7414_sl");
  Touch("sem.fastrtps_port7414_mutex");

  EXPECT_EQ(CleanSharedMemory(dir_), 3);
  for (const char* f : {"fastrtps_port7412", "fastrtps_port7412_el", "sem.fastrtps_port7412_mutex",
                        "fastrtps_port7413", "fastrtps_port7413_sl", "sem.fastrtps_port7413_mutex"}) {
    EXPECT_TRUE(Exists(f)) << f;
  }
  for (const char* f : {"fastrtps_port7414", "fastrtps_port7414_sl", "sem.fastrtps_port7414_mutex"}) {
    EXPECT_FALSE(Exists(f)) << f;
  }
  // a second pass removes nothing that is held
  EXPECT_EQ(CleanSharedMemory(dir_), 0);
  EXPECT_TRUE(Exists("fastrtps_port7413"));
  EXPECT_TRUE(Exists("fastrtps_port7413_sl"));
  ::close(ex);
  ::close(sh);
  EXPECT_EQ(CleanSharedMemory(dir_), 6);
}

TEST_F(CleanSharedMemoryTest, MissingDirectoryRemovesNothing) {
  EXPECT_EQ(CleanSharedMemory(dir_ + "/absent"), 0);
}

}  // namespace
}  // namespace groundcell::launcher
