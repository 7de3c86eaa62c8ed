#include "groundcell/cdr.hpp"

#include <cstring>
#include <memory>

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "groundcell/error.hpp"

namespace groundcell {

namespace {

std::unique_ptr<eprosima::fastdds::dds::TopicDataType> TypeSupportOf(const idl::RecordTypeInfo& type) {
  return std::unique_ptr<eprosima::fastdds::dds::TopicDataType>(type.make_pubsub_type());
}

}  // namespace

std::string SerializeCdr(const idl::RecordTypeInfo& type, const void* sample) {
  auto ts = TypeSupportOf(type);
  void* data = const_cast<void*>(sample);  // the type support's API is not const; it only reads
  eprosima::fastrtps::rtps::SerializedPayload_t payload(ts->getSerializedSizeProvider(data)());
  GC_DEMAND(ts->serialize(data, &payload));
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

void DeserializeCdr(const idl::RecordTypeInfo& type, std::string_view bytes, void* sample) {
  auto ts = TypeSupportOf(type);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<uint32_t>(bytes.size());
  bool ok = false;
  try {
    ok = bytes.size() >= 4 && ts->deserialize(&payload, sample);
  } catch (const std::exception&) {
    ok = false;  // Fast CDR throws NotEnoughMemoryException on a short buffer
  }
  if (!ok) {
    throw Error(std::string("not a CDR-serialized ") + type.name + " (" + std::to_string(bytes.size()) + " bytes)");
  }
}

}  // namespace groundcell
