// The groundcell-bus side of a ping-pong (bench/pingpong.hpp has the raw Fast DDS baseline): pings
// out and pongs in, or (echo) pings in and pongs out, on a participant made from `options`.
#pragma once

#include "groundcell/fastdds_bus.hpp"
#include "groundcell/topics.hpp"
#include "pingpong.hpp"

namespace groundcell::bench {

class BusPingPong : public PingPong {
 public:
  BusPingPong(const FastDdsBusOptions& options, bool echo) : bus_(options) {
    const auto& out = echo ? topics::kBenchPong : topics::kBenchPing;
    const auto& in = echo ? topics::kBenchPing : topics::kBenchPong;
    writer_ = bus_.Advertise(out);
    sub_ = bus_.Subscribe(in, [this](const BenchRecord& r, const SampleInfo&) { on_receive(r); });
  }
  void Send(const BenchRecord& r) override { writer_.Write(r); }
  int Matched() override { return writer_.MatchedReaders(); }

 private:
  FastDdsBus bus_;
  Writer<BenchRecord> writer_;
  Subscription sub_;
};

}  // namespace groundcell::bench
