#include "groundcell/answered_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"

namespace groundcell {

namespace {

constexpr char kMagic[17] = "groundcell.ans1\n";
constexpr size_t kHeader = 16;
constexpr size_t kEntry = 16;

std::string Encode(uint64_t id, int64_t at) {
  std::string b(kEntry, '\0');
  std::memcpy(b.data(), &id, 8);
  std::memcpy(b.data() + 8, &at, 8);
  return b;
}

}  // namespace

AnsweredJournal::AnsweredJournal(std::string path, int64_t horizon_ns, int64_t now_wall_ns)
    : path_(std::move(path)), horizon_ns_(horizon_ns) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  std::ifstream in(path_, std::ios::binary);
  if (in) {
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < kHeader || bytes.compare(0, kHeader, kMagic, kHeader) != 0) {
      loaded_.problem = "not an answered-inputs journal (" + std::to_string(bytes.size()) + " bytes, no header)";
    } else {
      const size_t whole = (bytes.size() - kHeader) / kEntry;
      if ((bytes.size() - kHeader) % kEntry != 0) {
        loaded_.problem =
            "a partial last entry (" + std::to_string((bytes.size() - kHeader) % kEntry) + " bytes) was dropped";
      }
      for (size_t i = 0; i < whole; ++i) {
        Entry e{};
        std::memcpy(&e.id, bytes.data() + kHeader + i * kEntry, 8);
        std::memcpy(&e.at_wall_ns, bytes.data() + kHeader + i * kEntry + 8, 8);
        if (now_wall_ns - e.at_wall_ns > horizon_ns_) {
          ++loaded_.expired;
          continue;
        }
        if (ids_.insert(e.id).second) order_.push_back(e);
      }
      loaded_.entries = ids_.size();
    }
    in.close();
    if (!loaded_.problem.empty() && loaded_.entries == 0 && loaded_.expired == 0) {
      std::filesystem::rename(path_, path_ + ".damaged", ec);
    }
  }
  Rewrite();
}

AnsweredJournal::~AnsweredJournal() {
  if (fd_ >= 0) ::close(fd_);
}

bool AnsweredJournal::Record(uint64_t id, int64_t now_wall_ns) {
  if (!ids_.insert(id).second) return false;
  order_.push_back({id, now_wall_ns});
  Forget(now_wall_ns);
  if (fd_ < 0) return true;  // in memory only
  const std::string b = Encode(id, now_wall_ns);
  const ssize_t n = ::write(fd_, b.data(), b.size());
  if (n != static_cast<ssize_t>(b.size())) {
    write_problem_ = path_ + ": " + (n < 0 ? std::strerror(errno) : "short write");
    ::close(fd_);
    fd_ = -1;
    return true;
  }
  ++on_disk_;
  // entries past the horizon stay in the file until it holds twice what is live
  if (on_disk_ > 2 * ids_.size() + 4096) {
    try {
      Rewrite();
    } catch (const Error& e) {
      write_problem_ = e.what();
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
    }
  }
  return true;
}

void AnsweredJournal::Forget(int64_t now_wall_ns) {
  while (!order_.empty() && now_wall_ns - order_.front().at_wall_ns > horizon_ns_) {
    ids_.erase(order_.front().id);
    order_.pop_front();
  }
}

void AnsweredJournal::Rewrite() {
  if (path_.empty()) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::string content(kMagic, kHeader);
  content.reserve(kHeader + order_.size() * kEntry);
  for (const Entry& e : order_) content += Encode(e.id, e.at_wall_ns);
  WriteFileAtomic(path_, content);
  on_disk_ = order_.size();
  OpenForAppend();
}

void AnsweredJournal::OpenForAppend() {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw Error(path_ + ": cannot open for appending: " + std::strerror(errno));
}

}  // namespace groundcell
