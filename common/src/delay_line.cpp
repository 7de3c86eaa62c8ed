#include "groundcell/delay_line.hpp"

#include <chrono>

#include "groundcell/clock.hpp"

namespace groundcell {

DelayLine::DelayLine() : thread_([this] { Loop(); }) {}

DelayLine::~DelayLine() {
  Stop();
}

void DelayLine::Post(int64_t due_ns, std::function<void()> work) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_) return;
    due_.emplace(due_ns, std::move(work));
  }
  cv_.notify_all();
}

void DelayLine::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
    due_.clear();
  }
  cv_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void DelayLine::Loop() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stopping_) {
    if (due_.empty()) {
      cv_.wait(lock);
      continue;
    }
    const int64_t now = MonotonicNowNs();
    auto first = due_.begin();
    if (first->first > now) {
      cv_.wait_for(lock, std::chrono::nanoseconds(first->first - now));
      continue;
    }
    std::function<void()> work = std::move(first->second);
    due_.erase(first);
    lock.unlock();
    work();
    lock.lock();
  }
}

}  // namespace groundcell
