#include <zlib.h>
#include <zstd.h>

#include "groundcell/error.hpp"
#include "groundcell/mcap.hpp"
#include "mcap_format.hpp"

namespace groundcell::mcap {

using namespace format;

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw Error(path + ": cannot create the MCAP file");
  std::string head(kMagic, sizeof kMagic);
  std::string header;
  PutString(header, options_.profile);
  PutString(header, options_.library);
  PutRecord(head, kHeader, header);
  Put(head);
  std::fflush(file_);  // a reader of the unfinished file sees a whole beginning
}

Writer::~Writer() {
  try {
    Close();
  } catch (const Error&) {
    // a destructor cannot report; Close() called first does
  }
}

void Writer::Put(std::string_view bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw Error(path_ + ": cannot write the MCAP file (disk full?)");
  }
  data_crc_ = static_cast<uint32_t>(crc32(data_crc_, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
  position_ += bytes.size();
}

uint16_t Writer::AddSchema(std::string_view name, std::string_view encoding, std::string_view data) {
  GC_DEMAND(file_ != nullptr && schemas_.size() < 65534);
  Schema s{static_cast<uint16_t>(schemas_.size() + 1), std::string(name), std::string(encoding), std::string(data)};
  std::string out;
  PutRecord(out, kSchema, SchemaBody(s));
  Put(out);
  std::fflush(file_);
  schemas_.push_back(std::move(s));
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  return schemas_.back().id;
}

uint16_t Writer::AddChannel(std::string_view topic, uint16_t schema_id, std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata) {
  GC_DEMAND(file_ != nullptr && channels_.size() < 65535 && schema_id >= 1 && schema_id <= schemas_.size());
  Channel c{static_cast<uint16_t>(channels_.size()), schema_id, std::string(topic), std::string(message_encoding), metadata};
  std::string out;
  PutRecord(out, kChannel, ChannelBody(c));
  Put(out);
  std::fflush(file_);
  channels_.push_back(std::move(c));
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  return channels_.back().id;
}

void Writer::AddMetadata(const Metadata& metadata) {
  GC_DEMAND(file_ != nullptr);
  std::string body;
  PutString(body, metadata.name);
  PutMap(body, metadata.entries);
  std::string out;
  PutRecord(out, kMetadata, body);
  metadata_index_.emplace_back(position_, out.size());
  metadata_names_.push_back(metadata.name);
  Put(out);
  stats_.metadata_count = static_cast<uint32_t>(metadata_index_.size());
}

void Writer::Write(const Message& m) {
  GC_DEMAND(file_ != nullptr && m.channel_id < channels_.size());
  if (chunk_.empty()) {
    chunk_start_ = m.log_time;
    chunk_end_ = m.log_time;
  }
  chunk_start_ = std::min(chunk_start_, m.log_time);
  chunk_end_ = std::max(chunk_end_, m.log_time);
  chunk_messages_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  std::string body;
  Put16(body, m.channel_id);
  Put32(body, m.sequence);
  Put64(body, m.log_time);
  Put64(body, m.publish_time);
  body += m.data;
  PutRecord(chunk_, kMessage, body);
  if (stats_.message_count == 0) {
    stats_.message_start_time = m.log_time;
    stats_.message_end_time = m.log_time;
  }
  stats_.message_start_time = std::min(stats_.message_start_time, m.log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, m.log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[m.channel_id];
  if (chunk_.size() >= options_.chunk_bytes) Flush();
}

void Writer::Flush() {
  if (file_ == nullptr) return;
  if (!chunk_.empty()) {
    std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
    const size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), 3);
    GC_DEMAND(!ZSTD_isError(n));
    compressed.resize(n);
    std::string body;
    Put64(body, chunk_start_);
    Put64(body, chunk_end_);
    Put64(body, chunk_.size());
    Put32(body, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(chunk_.data()), chunk_.size())));
    PutString(body, "zstd");
    Put64(body, compressed.size());
    body += compressed;
    std::string out;
    PutRecord(out, kChunk, body);
    ChunkIndex ci{chunk_start_, chunk_end_, position_, out.size(), 0, compressed.size(), chunk_.size(), {}};
    // each channel's message index, after the chunk
    uint64_t at = position_ + out.size();
    for (const auto& [channel, entries] : chunk_messages_) {
      std::string mi;
      Put16(mi, channel);
      Put32(mi, static_cast<uint32_t>(entries.size() * 16));
      for (const auto& [log_time, offset] : entries) {
        Put64(mi, log_time);
        Put64(mi, offset);
      }
      std::string rec;
      PutRecord(rec, kMessageIndex, mi);
      ci.message_index_offsets[channel] = at;
      at += rec.size();
      ci.message_index_length += rec.size();
      out += rec;
    }
    Put(out);
    chunk_indexes_.push_back(std::move(ci));
    stats_.chunk_count = static_cast<uint32_t>(chunk_indexes_.size());
    chunk_.clear();
    chunk_messages_.clear();
  }
  if (std::fflush(file_) != 0) throw Error(path_ + ": cannot write the MCAP file (disk full?)");
}

void Writer::Close() {
  if (file_ == nullptr) return;
  Flush();
  std::string end;
  std::string crc;
  Put32(crc, data_crc_);
  PutRecord(end, kDataEnd, crc);
  Put(end);

  // the summary: one group per record kind, each located by a summary offset
  const uint64_t summary_start = position_;
  std::string summary;
  std::vector<std::tuple<uint8_t, uint64_t, uint64_t>> groups;
  auto group = [&](uint8_t opcode, const std::vector<std::string>& bodies) {
    if (bodies.empty()) return;
    const uint64_t start = summary_start + summary.size();
    for (const std::string& b : bodies) PutRecord(summary, opcode, b);
    groups.emplace_back(opcode, start, summary_start + summary.size() - start);
  };
  std::vector<std::string> bodies;
  for (const Schema& s : schemas_) bodies.push_back(SchemaBody(s));
  group(kSchema, bodies);
  bodies.clear();
  for (const Channel& c : channels_) bodies.push_back(ChannelBody(c));
  group(kChannel, bodies);
  {
    std::string st;
    Put64(st, stats_.message_count);
    Put16(st, stats_.schema_count);
    Put32(st, stats_.channel_count);
    Put32(st, stats_.attachment_count);
    Put32(st, stats_.metadata_count);
    Put32(st, stats_.chunk_count);
    Put64(st, stats_.message_start_time);
    Put64(st, stats_.message_end_time);
    Put32(st, static_cast<uint32_t>(stats_.channel_message_counts.size() * 10));
    for (const auto& [channel, count] : stats_.channel_message_counts) {
      Put16(st, channel);
      Put64(st, count);
    }
    group(kStatistics, {st});
  }
  bodies.clear();
  for (size_t k = 0; k < metadata_index_.size(); ++k) {
    std::string mi;
    Put64(mi, metadata_index_[k].first);
    Put64(mi, metadata_index_[k].second);
    PutString(mi, metadata_names_[k]);
    bodies.push_back(mi);
  }
  group(kMetadataIndex, bodies);
  bodies.clear();
  for (const ChunkIndex& ci : chunk_indexes_) {
    std::string b;
    Put64(b, ci.start_time);
    Put64(b, ci.end_time);
    Put64(b, ci.offset);
    Put64(b, ci.length);
    Put32(b, static_cast<uint32_t>(ci.message_index_offsets.size() * 10));
    for (const auto& [channel, offset] : ci.message_index_offsets) {
      Put16(b, channel);
      Put64(b, offset);
    }
    Put64(b, ci.message_index_length);
    PutString(b, "zstd");
    Put64(b, ci.compressed_size);
    Put64(b, ci.uncompressed_size);
    bodies.push_back(b);
  }
  group(kChunkIndex, bodies);

  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [opcode, start, length] : groups) {
    std::string so;
    so += static_cast<char>(opcode);
    Put64(so, start);
    Put64(so, length);
    PutRecord(summary, kSummaryOffset, so);
  }
  // the footer's CRC covers the summary, the summary offsets and the footer up to the CRC itself
  std::string footer;
  footer += static_cast<char>(kFooter);
  Put64(footer, 20);
  Put64(footer, summary_start);
  Put64(footer, summary_offset_start);
  uint32_t crc_value = static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(summary.data()), summary.size()));
  crc_value = static_cast<uint32_t>(crc32(crc_value, reinterpret_cast<const Bytef*>(footer.data()), footer.size()));
  Put32(footer, crc_value);
  std::string tail = summary + footer + std::string(kMagic, sizeof kMagic);
  std::FILE* f = file_;
  file_ = nullptr;
  const bool written = std::fwrite(tail.data(), 1, tail.size(), f) == tail.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) throw Error(path_ + ": cannot write the MCAP file's summary (disk full?)");
}

}  // namespace groundcell::mcap
