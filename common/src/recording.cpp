#include "groundcell/recording.hpp"

#include <filesystem>

#include "groundcell/cdr.hpp"
#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/idl_text.hpp"

namespace groundcell {

RecordingWriter::RecordingWriter(const std::string& path, size_t chunk_bytes) {
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) {
    std::error_code ec;  // not filesystem_error: the contract is groundcell::Error
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(path + ": cannot create the recording's directory (" + ec.message() + ")");
  }
  mcap::WriterOptions o;
  o.chunk_bytes = chunk_bytes;
  writer_ = std::make_unique<mcap::Writer>(path, o);
}

RecordingWriter::~RecordingWriter() = default;

void RecordingWriter::AddTopic(const TopicSpec& topic, const idl::RecordTypeInfo& type) {
  if (channels_.count(topic.name) != 0) return;
  auto s = schemas_.find(type.dds_type_name);
  if (s == schemas_.end()) {
    s = schemas_.emplace(type.dds_type_name, writer_->AddSchema(type.dds_type_name, "omgidl", idl::SchemaText(type.dds_type_name))).first;
  }
  const uint16_t id = writer_->AddChannel(topic.name, s->second, "cdr",
                                          {{"record_type", type.name}, {"qos_profile", std::string(topic.profile)}});
  channels_.emplace(std::string(topic.name), Chan{id, 0});
}

void RecordingWriter::Write(std::string_view topic, std::string_view cdr, int64_t log_wall_ns, int64_t publish_wall_ns) {
  auto it = channels_.find(topic);
  GC_DEMAND(it != channels_.end());
  mcap::Message m;
  m.channel_id = it->second.id;
  m.sequence = it->second.sequence++;
  m.log_time = static_cast<uint64_t>(std::max<int64_t>(log_wall_ns, 0));
  m.publish_time = static_cast<uint64_t>(std::max<int64_t>(publish_wall_ns, 0));
  m.data = std::string(cdr);
  const uint32_t chunks = writer_->statistics().chunk_count;
  if (oldest_unflushed_ns_ == 0) oldest_unflushed_ns_ = log_wall_ns;
  writer_->Write(m);
  if (writer_->statistics().chunk_count != chunks) oldest_unflushed_ns_ = 0;  // the chunk filled and went out
}

void RecordingWriter::FlushIfOlder(int64_t now_wall_ns, int64_t age_ns) {
  if (oldest_unflushed_ns_ != 0 && now_wall_ns - oldest_unflushed_ns_ >= age_ns) Flush();
}

void RecordingWriter::Flush() {
  writer_->Flush();
  oldest_unflushed_ns_ = 0;
}

void RecordingWriter::Close(const std::vector<mcap::Metadata>& metadata) {
  for (const mcap::Metadata& m : metadata) writer_->AddMetadata(m);
  writer_->Close();
}

uint64_t RecordingWriter::count() const { return writer_->statistics().message_count; }
const std::string& RecordingWriter::path() const { return writer_->path(); }

Recording ReadRecording(const std::string& path) { return RecordingOf(mcap::ReadFile(path), path); }

Recording RecordingOf(const mcap::File& f, const std::string& path) {
  Recording r;
  std::map<uint16_t, std::pair<std::string, const idl::RecordTypeInfo*>> chans;
  for (const auto& [id, ch] : f.channels) {
    const std::string what = path + ": channel " + std::to_string(id) + " (" + ch.topic + ")";
    if (FindTopic(ch.topic) == nullptr) throw Error(what + ": not a groundcell topic");
    if (ch.message_encoding != "cdr") throw Error(what + ": messages in '" + ch.message_encoding + "', not cdr");
    const mcap::Schema& s = f.schemas.at(ch.schema_id);
    const idl::RecordTypeInfo* type = idl::FindRecordType(s.name);
    if (type == nullptr || s.encoding != "omgidl") {
      throw Error(what + ": schema '" + s.name + "' (" + s.encoding + ") is no groundcell record type");
    }
    if (type->name != std::string(FindTopic(ch.topic)->type)) {
      throw Error(what + ": carries " + s.name + ", the topic carries " + std::string(FindTopic(ch.topic)->type));
    }
    if (s.data != idl::SchemaText(s.name)) {
      throw Error(what + ": recorded with another record contract (its IDL text, SHA-256 " +
                  Sha256Hex(s.data).substr(0, 16) + ", is not this build's, " + Sha256Hex(idl::SchemaText(s.name)).substr(0, 16) +
                  ")");
    }
    chans[id] = {ch.topic, type};
    r.channel_types[ch.topic] = type->name;
  }
  r.messages.reserve(f.messages.size());
  for (const mcap::Message& m : f.messages) {
    RecordedMessage rm;
    rm.topic = chans.at(m.channel_id).first;
    rm.type = chans.at(m.channel_id).second;
    rm.sequence = m.sequence;
    rm.log_wall_ns = static_cast<int64_t>(m.log_time);
    rm.publish_wall_ns = static_cast<int64_t>(m.publish_time);
    rm.cdr = m.data;
    r.messages.push_back(std::move(rm));
  }
  r.metadata = f.metadata;
  return r;
}

void DecodeRecord(const RecordedMessage& m, void* sample) {
  try {
    DeserializeCdr(*m.type, m.cdr, sample);
  } catch (const Error& e) {
    throw Error(m.topic + " message " + std::to_string(m.sequence) + ": " + e.what());
  }
}

nlohmann::json RecordJson(const RecordedMessage& m, bool canonical) {
  void* sample = m.type->create();
  try {
    DecodeRecord(m, sample);
  } catch (const Error&) {
    m.type->destroy(sample);
    throw;
  }
  nlohmann::json j = m.type->to_json(sample, canonical);
  m.type->destroy(sample);
  return j;
}

}  // namespace groundcell
