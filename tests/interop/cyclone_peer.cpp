// The Cyclone DDS side of the vendor-neutrality test: a peer written against Cyclone's C API and
// the idlc-generated C types. `write` publishes a deterministic sample on every topic of the mesh
// (QoS from the same profiles as Fast DDS), again every 100 ms (a volatile reader that matched
// late misses the first) until SIGTERM; `read` takes one sample from every topic and prints it
// as a JSON line {"topic":..., "record":...}.
//
//   cyclone_peer write|read --domain D --seed S [--timeout SECONDS]
#include <dds/dds.h>

#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_cyclone.hpp"
#include "groundcell/cyclone_qos.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"

namespace {

volatile sig_atomic_t g_stop = 0;
void OnTerm(int) { g_stop = 1; }

struct Endpoint {
  const groundcell::TopicSpec* topic;
  const groundcell::cyc::CycloneTypeInfo* type;
  dds_entity_t entity = 0;
  bool done = false;
};

int Usage() {
  std::fprintf(stderr, "usage: cyclone_peer write|read --domain D --seed S [--timeout SECONDS]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage();
  const std::string mode = argv[1];
  int domain = -1;
  uint64_t seed = 0;
  double timeout_s = 20;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else if (k == "--seed") {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (k == "--timeout") {
      timeout_s = std::atof(argv[i + 1]);
    } else {
      return Usage();
    }
  }
  if ((mode != "write" && mode != "read") || domain < 0) return Usage();
  const std::string uri = "file://" + groundcell::SourceRoot() + "/qos/cyclonedds.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 0);

  const groundcell::QosLibrary lib = groundcell::QosLibrary::LoadFastDdsXml(groundcell::DefaultQosFile());
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (pp < 0) {
    std::fprintf(stderr, "cyclone_peer: dds_create_participant: %s\n", dds_strretcode(pp));
    return 1;
  }
  std::vector<Endpoint> eps;
  for (const groundcell::TopicSpec* t : groundcell::AllTopics()) {
    Endpoint ep{t, groundcell::cyc::FindCycloneType(std::string(t->type))};
    if (ep.type == nullptr) {
      std::fprintf(stderr, "cyclone_peer: no Cyclone type %s\n", std::string(t->type).c_str());
      return 1;
    }
    const dds_entity_t topic = dds_create_topic(pp, ep.type->descriptor, std::string(t->name).c_str(), nullptr, nullptr);
    if (topic < 0) {
      std::fprintf(stderr, "cyclone_peer: topic %s: %s\n", std::string(t->name).c_str(), dds_strretcode(topic));
      return 1;
    }
    const groundcell::QosProfile* prof =
        mode == "write" ? lib.Writer(std::string(t->profile)) : lib.Reader(std::string(t->profile));
    dds_qos_t* qos = groundcell::ToCycloneQos(*prof);
    ep.entity = mode == "write" ? dds_create_writer(pp, topic, qos, nullptr) : dds_create_reader(pp, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (ep.entity < 0) {
      std::fprintf(stderr, "cyclone_peer: endpoint %s: %s\n", std::string(t->name).c_str(), dds_strretcode(ep.entity));
      return 1;
    }
    eps.push_back(ep);
  }

  std::signal(SIGTERM, OnTerm);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  size_t done = 0;
  auto next_round = std::chrono::steady_clock::now();
  while (!g_stop && (mode == "write" || done < eps.size()) && std::chrono::steady_clock::now() < end) {
    const bool round = std::chrono::steady_clock::now() >= next_round;
    if (round) next_round += std::chrono::milliseconds(100);
    for (Endpoint& ep : eps) {
      if (mode == "write") {
        if (!round) continue;
        dds_publication_matched_status_t st;
        dds_get_publication_matched_status(ep.entity, &st);
        if (st.current_count == 0) continue;
        void* sample = dds_alloc(ep.type->size);
        std::memset(sample, 0, ep.type->size);
        ep.type->fill(sample, seed);
        const dds_return_t rc = dds_write(ep.entity, sample);
        dds_sample_free(sample, ep.type->descriptor, DDS_FREE_ALL);
        if (rc != DDS_RETCODE_OK) {
          std::fprintf(stderr, "cyclone_peer: write %s: %s\n", std::string(ep.topic->name).c_str(), dds_strretcode(rc));
          return 1;
        }
        if (!ep.done) ++done;
        ep.done = true;
      } else {
        if (ep.done) continue;
        void* samples[1] = {nullptr};
        dds_sample_info_t info[1];
        const dds_return_t n = dds_take(ep.entity, samples, info, 1, 1);
        if (n > 0) {
          if (info[0].valid_data) {
            nlohmann::json line;
            line["topic"] = std::string(ep.topic->name);
            line["record"] = ep.type->to_json(samples[0], false);
            std::printf("%s\n", groundcell::CanonicalDump(line).c_str());
            std::fflush(stdout);
            ep.done = true;
            ++done;
          }
          dds_return_loan(ep.entity, samples, n);
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (mode == "write") {
    for (Endpoint& ep : eps) dds_wait_for_acks(ep.entity, DDS_SECS(5));
  }
  dds_delete(pp);
  if (done < eps.size()) {
    std::fprintf(stderr, "cyclone_peer: %s completed %zu of %zu topics before the timeout\n", mode.c_str(), done,
                 eps.size());
    for (const Endpoint& ep : eps) {
      if (!ep.done) std::fprintf(stderr, "  missing: %s\n", std::string(ep.topic->name).c_str());
    }
    return 1;
  }
  return 0;
}
