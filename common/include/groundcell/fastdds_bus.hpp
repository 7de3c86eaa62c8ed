// The bus over Fast DDS: one participant per process, profiles loaded by name from the QoS file.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "groundcell/bus.hpp"
#include "groundcell/dds_security.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantListener;
class Publisher;
class Subscriber;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace groundcell {

struct FastDdsBusOptions {
  int domain = 0;
  std::string qos_file;                                   // empty: DefaultQosFile()
  std::string participant_profile = "groundcell.participant";
  std::string participant_name;                           // shown in discovery, e.g. the service name
  /** Optional: told of every participant, reader and writer discovered or lost (groundcell discovery). */
  eprosima::fastdds::dds::DomainParticipantListener* discovery_listener = nullptr;
  /**
   * An observer (the watchdog, the ledger, a client) keeps every record it receives however late:
   * its readers take the topic's profile without its LIFESPAN. A gate must not act on a record
   * past its lifespan; whoever accounts for every turn must still see it (docs/qos.md).
   */
  bool observer = false;
  /** Optional: told each time a reader or writer of this participant matches or unmatches a remote one. */
  std::function<void(const std::string& line)> match_log = nullptr;
  /** The DDS Security identity this participant takes (docs/security.md); none: plain DDS. */
  DdsIdentity security = {};
};

/**
 * A participant's GUID prefix as "process.participant", for logs: the process number Fast DDS puts
 * in every prefix (its own number, not the Linux PID) and the participant number within it.
 */
std::string ParticipantTag(const unsigned char* guid_prefix);

class FastDdsBus : public Bus {
 public:
  /** Creates the participant; throws Error naming the profile file or domain on failure. */
  explicit FastDdsBus(const FastDdsBusOptions& options);
  ~FastDdsBus() override;

  std::unique_ptr<RawWriter> CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                          const std::string& partition = "") override;
  std::unique_ptr<RawReader> CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                          RawHandlers handlers) override;
  std::string_view Kind() const override { return "fastdds"; }

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }

 private:
  eprosima::fastdds::dds::Topic* TopicFor(const TopicSpec& topic, const idl::RecordTypeInfo& type);
  /** The publisher (subscriber) of a partition, made on first use; "": the default partition's. */
  eprosima::fastdds::dds::Publisher* PublisherIn(const std::string& partition);
  eprosima::fastdds::dds::Subscriber* SubscriberIn(const std::string& partition);

  std::mutex mu_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;    // the default partition
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
  bool observer_ = false;
  std::function<void(const std::string&)> match_log_;
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
};

}  // namespace groundcell
