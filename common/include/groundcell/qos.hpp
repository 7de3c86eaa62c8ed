// QoS profiles, read from the Fast DDS XML profile file (qos/fastdds/groundcell.xml). Fast DDS
// loads the same file natively; this reader serves the in-memory bus, Cyclone peers, the QoS
// table in docs/ and the checks that every topic names a profile.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace groundcell {

/** The policies groundcell sets per topic. Durations absent = infinite. */
struct QosProfile {
  enum class Reliability { kBestEffort, kReliable };
  enum class Durability { kVolatile, kTransientLocal };
  enum class History { kKeepLast, kKeepAll };
  enum class Liveliness { kAutomatic, kManualByParticipant, kManualByTopic };

  std::string name;
  Reliability reliability = Reliability::kBestEffort;
  Durability durability = Durability::kVolatile;
  History history = History::kKeepLast;
  int depth = 1;
  std::optional<std::chrono::nanoseconds> deadline;
  std::optional<std::chrono::nanoseconds> lifespan;
  Liveliness liveliness = Liveliness::kAutomatic;
  std::optional<std::chrono::nanoseconds> lease_duration;
  std::optional<std::chrono::nanoseconds> announcement_period;
  int max_samples = -1;
  int max_instances = -1;
  int max_samples_per_instance = -1;

  bool operator==(const QosProfile&) const = default;
};

/** Writer and reader profiles by name, as loaded from one profile file. */
class QosLibrary {
 public:
  /** Loads data_writer and data_reader profiles; malformed XML or values throw ConfigError. */
  static QosLibrary LoadFastDdsXml(const std::string& path);

  const QosProfile* Writer(const std::string& name) const;
  const QosProfile* Reader(const std::string& name) const;
  /** Names that have both a writer and a reader profile. */
  std::vector<std::string> Names() const;
  bool HasParticipantProfile(const std::string& name) const;
  /**
   * How soon after a participant of that profile falls silent its peers may drop it: the lease
   * minus one announcement (its last one may have gone out that long before it stopped).
   * nullopt: never (infinite lease or unknown profile).
   */
  std::optional<std::chrono::nanoseconds> ParticipantDroppedAfter(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, QosProfile> writers_;
  std::map<std::string, QosProfile> readers_;
  struct Participant {
    std::optional<std::chrono::nanoseconds> lease;
    std::optional<std::chrono::nanoseconds> announcement;
  };
  std::map<std::string, Participant> participants_;
};

/** qos/fastdds/groundcell.xml of this source tree, unless GROUNDCELL_QOS_FILE says otherwise. */
std::string DefaultQosFile();
/** Root of the groundcell source tree (cells/, qos/, deploy/...); GROUNDCELL_HOME overrides. */
std::string SourceRoot();

/**
 * The Markdown table of every topic (AllTopics()) with its record type, QoS and publishers, as
 * docs/qos.md shows it. Throws Error when a topic names a profile the library does not have.
 */
std::string TopicQosTable(const QosLibrary& lib);

/** "250 ms", "infinite": for tables and messages. */
std::string FormatDuration(const std::optional<std::chrono::nanoseconds>& d);

}  // namespace groundcell
