#include "groundcell/qos.hpp"

#include <tinyxml2.h>

#include <cstdlib>
#include <string>

#include "groundcell/error.hpp"
#include "groundcell/topics.hpp"

#ifndef GC_SOURCE_DIR
#error "GC_SOURCE_DIR must be defined by the build"
#endif

namespace groundcell {

namespace {

using tinyxml2::XMLElement;

[[noreturn]] void Bad(const std::string& file, const XMLElement* e, const std::string& msg) {
  throw ConfigError(file, e != nullptr ? e->GetLineNum() : 0, e != nullptr ? e->Name() : "", msg);
}

std::string Text(const std::string& file, const XMLElement* e) {
  const char* t = e->GetText();
  if (t == nullptr) Bad(file, e, "expected a value");
  return t;
}

long Integer(const std::string& file, const XMLElement* e) {
  const std::string t = Text(file, e);
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (end == t.c_str() || *end != '\0') Bad(file, e, "expected an integer, found '" + t + "'");
  return v;
}

std::optional<std::chrono::nanoseconds> Duration(const std::string& file, const XMLElement* e) {
  long long total = 0;
  bool infinite = false;
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const std::string name = c->Name();
    const std::string t = Text(file, c);
    if (t == "DURATION_INFINITY" || t == "DURATION_INFINITE_SEC" || t == "DURATION_INFINITE_NSEC") {
      infinite = true;
      continue;
    }
    if (name == "sec") {
      total += static_cast<long long>(Integer(file, c)) * 1000000000LL;
    } else if (name == "nanosec") {
      total += Integer(file, c);
    } else {
      Bad(file, c, "unknown duration field (want sec, nanosec)");
    }
  }
  if (infinite) return std::nullopt;
  return std::chrono::nanoseconds(total);
}

QosProfile ReadProfile(const std::string& file, const XMLElement* p, bool writer) {
  QosProfile q;
  q.name = p->Attribute("profile_name");
  for (const XMLElement* sec = p->FirstChildElement(); sec != nullptr; sec = sec->NextSiblingElement()) {
    const std::string s = sec->Name();
    if (s == "topic") {
      for (const XMLElement* t = sec->FirstChildElement(); t != nullptr; t = t->NextSiblingElement()) {
        const std::string tn = t->Name();
        if (tn == "historyQos") {
          for (const XMLElement* h = t->FirstChildElement(); h != nullptr; h = h->NextSiblingElement()) {
            const std::string hn = h->Name();
            if (hn == "kind") {
              const std::string k = Text(file, h);
              if (k == "KEEP_LAST") {
                q.history = QosProfile::History::kKeepLast;
              } else if (k == "KEEP_ALL") {
                q.history = QosProfile::History::kKeepAll;
              } else {
                Bad(file, h, "unknown history kind '" + k + "'");
              }
            } else if (hn == "depth") {
              q.depth = static_cast<int>(Integer(file, h));
              if (q.depth < 1) Bad(file, h, "history depth must be at least 1");
            } else {
              Bad(file, h, "unknown historyQos field");
            }
          }
        } else if (tn == "resourceLimitsQos") {
          for (const XMLElement* r = t->FirstChildElement(); r != nullptr; r = r->NextSiblingElement()) {
            const std::string rn = r->Name();
            const int v = static_cast<int>(Integer(file, r));
            if (rn == "max_samples") {
              q.max_samples = v;
            } else if (rn == "max_instances") {
              q.max_instances = v;
            } else if (rn == "max_samples_per_instance") {
              q.max_samples_per_instance = v;
            } else if (rn != "allocated_samples" && rn != "extra_samples") {
              Bad(file, r, "unknown resourceLimitsQos field");
            }
          }
        } else {
          Bad(file, t, "unsupported topic setting");
        }
      }
    } else if (s == "qos") {
      for (const XMLElement* e = sec->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
        const std::string en = e->Name();
        if (en == "durability") {
          const std::string k = Text(file, e->FirstChildElement("kind") ? e->FirstChildElement("kind") : e);
          if (k == "VOLATILE") {
            q.durability = QosProfile::Durability::kVolatile;
          } else if (k == "TRANSIENT_LOCAL") {
            q.durability = QosProfile::Durability::kTransientLocal;
          } else {
            Bad(file, e, "durability '" + k + "' is not used by groundcell (VOLATILE or TRANSIENT_LOCAL)");
          }
        } else if (en == "reliability") {
          const XMLElement* k = e->FirstChildElement("kind");
          if (k == nullptr) Bad(file, e, "reliability needs a kind");
          const std::string kv = Text(file, k);
          if (kv == "RELIABLE") {
            q.reliability = QosProfile::Reliability::kReliable;
          } else if (kv == "BEST_EFFORT") {
            q.reliability = QosProfile::Reliability::kBestEffort;
          } else {
            Bad(file, k, "unknown reliability kind '" + kv + "'");
          }
        } else if (en == "deadline") {
          const XMLElement* d = e->FirstChildElement("period");
          if (d == nullptr) Bad(file, e, "deadline needs a period");
          q.deadline = Duration(file, d);
        } else if (en == "lifespan") {
          const XMLElement* d = e->FirstChildElement("duration");
          if (d == nullptr) Bad(file, e, "lifespan needs a duration");
          q.lifespan = Duration(file, d);
        } else if (en == "liveliness") {
          for (const XMLElement* l = e->FirstChildElement(); l != nullptr; l = l->NextSiblingElement()) {
            const std::string ln = l->Name();
            if (ln == "kind") {
              const std::string k = Text(file, l);
              if (k == "AUTOMATIC") {
                q.liveliness = QosProfile::Liveliness::kAutomatic;
              } else if (k == "MANUAL_BY_PARTICIPANT") {
                q.liveliness = QosProfile::Liveliness::kManualByParticipant;
              } else if (k == "MANUAL_BY_TOPIC") {
                q.liveliness = QosProfile::Liveliness::kManualByTopic;
              } else {
                Bad(file, l, "unknown liveliness kind '" + k + "'");
              }
            } else if (ln == "lease_duration") {
              q.lease_duration = Duration(file, l);
            } else if (ln == "announcement_period") {
              q.announcement_period = Duration(file, l);
            } else {
              Bad(file, l, "unknown liveliness field");
            }
          }
        } else if (en == "data_sharing") {
          // transport detail, not a topic policy: left to Fast DDS
        } else {
          Bad(file, e, "unsupported qos policy (groundcell reads durability, reliability, deadline, lifespan, "
                       "liveliness)");
        }
      }
    } else if (s != "historyMemoryPolicy" && s != "times" && s != "propertiesPolicy") {
      Bad(file, sec, "unsupported profile section");
    }
  }
  if (writer && q.lease_duration && q.announcement_period && *q.announcement_period >= *q.lease_duration) {
    Bad(file, p, "liveliness announcement_period must be below lease_duration");
  }
  if (q.history == QosProfile::History::kKeepLast && q.max_samples_per_instance > 0 &&
      q.depth > q.max_samples_per_instance) {
    Bad(file, p, "history depth exceeds max_samples_per_instance");
  }
  return q;
}

}  // namespace

QosLibrary QosLibrary::LoadFastDdsXml(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw ConfigError(path, doc.ErrorLineNum(), "", std::string("cannot load QoS profiles: ") + doc.ErrorStr());
  }
  QosLibrary lib;
  lib.path_ = path;
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "dds") throw ConfigError(path, 1, "", "root element must be <dds>");
  const XMLElement* profiles = root->FirstChildElement("profiles");
  if (profiles == nullptr) throw ConfigError(path, root->GetLineNum(), "dds", "no <profiles> element");
  for (const XMLElement* p = profiles->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
    const std::string kind = p->Name();
    const char* name = p->Attribute("profile_name");
    if (kind == "transport_descriptors") continue;
    if (name == nullptr) Bad(path, p, "profile without profile_name");
    if (kind == "participant") {
      Participant& part = lib.participants_[name];
      const XMLElement* rtps = p->FirstChildElement("rtps");
      const XMLElement* builtin = rtps != nullptr ? rtps->FirstChildElement("builtin") : nullptr;
      const XMLElement* disc = builtin != nullptr ? builtin->FirstChildElement("discovery_config") : nullptr;
      if (disc != nullptr) {
        if (const XMLElement* l = disc->FirstChildElement("leaseDuration")) part.lease = Duration(path, l);
        if (const XMLElement* a = disc->FirstChildElement("leaseAnnouncement")) part.announcement = Duration(path, a);
      }
    } else if (kind == "data_writer" || kind == "data_reader") {
      auto& map = kind == "data_writer" ? lib.writers_ : lib.readers_;
      if (map.count(name) != 0) Bad(path, p, std::string("duplicate profile '") + name + "'");
      map[name] = ReadProfile(path, p, kind == "data_writer");
    } else {
      Bad(path, p, "unsupported profile kind");
    }
  }
  return lib;
}

const QosProfile* QosLibrary::Writer(const std::string& name) const {
  auto it = writers_.find(name);
  return it == writers_.end() ? nullptr : &it->second;
}

const QosProfile* QosLibrary::Reader(const std::string& name) const {
  auto it = readers_.find(name);
  return it == readers_.end() ? nullptr : &it->second;
}

std::vector<std::string> QosLibrary::Names() const {
  std::vector<std::string> out;
  for (const auto& [name, p] : writers_) {
    if (readers_.count(name) != 0) out.push_back(name);
  }
  return out;
}

bool QosLibrary::HasParticipantProfile(const std::string& name) const { return participants_.count(name) != 0; }

std::optional<std::chrono::nanoseconds> QosLibrary::ParticipantDroppedAfter(const std::string& name) const {
  const auto it = participants_.find(name);
  if (it == participants_.end() || !it->second.lease) return std::nullopt;
  return *it->second.lease - it->second.announcement.value_or(std::chrono::nanoseconds(0));
}

std::string SourceRoot() {
  const char* env = std::getenv("GROUNDCELL_HOME");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(GC_SOURCE_DIR);
}

std::string DefaultQosFile() {
  const char* env = std::getenv("GROUNDCELL_QOS_FILE");
  if (env != nullptr && *env != '\0') return env;
  return SourceRoot() + "/qos/fastdds/groundcell.xml";
}

std::string TopicQosTable(const QosLibrary& lib) {
  std::string out =
      "| topic | record | profile | reliability | durability | history | deadline | lifespan (writer / reader) | publishers | why |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TopicSpec* t : AllTopics()) {
    const QosProfile* w = lib.Writer(std::string(t->profile));
    const QosProfile* r = lib.Reader(std::string(t->profile));
    if (w == nullptr || r == nullptr) {
      throw Error(lib.path() + ": topic " + std::string(t->name) + " names profile '" + std::string(t->profile) +
                  "', which has no data_writer and data_reader profile");
    }
    out += "| `" + std::string(t->name) + "` | " + std::string(t->type) + " | " + std::string(t->profile) + " | " +
           (w->reliability == QosProfile::Reliability::kReliable ? "reliable" : "best effort") + " | " +
           (w->durability == QosProfile::Durability::kTransientLocal ? "transient local" : "volatile") + " | " +
           (w->history == QosProfile::History::kKeepLast ? "keep last " + std::to_string(w->depth)
            : w->max_samples_per_instance > 0 ? "keep all, at most " + std::to_string(w->max_samples_per_instance)
                                               : "keep all") +
           " | " + FormatDuration(r->deadline) + " | " +
           (w->lifespan == r->lifespan ? FormatDuration(w->lifespan)
                                       : FormatDuration(w->lifespan) + " / " + FormatDuration(r->lifespan)) +
           " | " +
           std::string(t->publishers) + " | " + std::string(t->why) + " |\n";
  }
  return out;
}

std::string FormatDuration(const std::optional<std::chrono::nanoseconds>& d) {
  if (!d) return "infinite";
  const long long ns = d->count();
  if (ns % 1000000000LL == 0) return std::to_string(ns / 1000000000LL) + " s";
  if (ns % 1000000LL == 0) return std::to_string(ns / 1000000LL) + " ms";
  if (ns % 1000LL == 0) return std::to_string(ns / 1000) + " us";
  return std::to_string(ns) + " ns";  // not "0 us" for 500 ns
}

}  // namespace groundcell
