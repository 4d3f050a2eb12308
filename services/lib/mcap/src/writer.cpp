#include "ddsbot_mcap/writer.hpp"

#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <stdexcept>

#include "bytes.hpp"

namespace ddsbot::mcap {

using detail::Out;

namespace {

// zstd's fast end: a recorder compresses as the run goes, on the graph's cores.
constexpr int kZstdLevel = 1;

Bytes record(Opcode op, const Bytes& body) {
  Bytes out;
  out.reserve(body.size() + 9);
  Out o(out);
  o.u8(static_cast<std::uint8_t>(op));
  o.u64(body.size());
  o.raw(body.data(), body.size());
  return out;
}

Bytes schema_body(const Schema& s) {
  Bytes b;
  Out o(b);
  o.u16(s.id);
  o.string(s.name);
  o.string(s.encoding);
  o.bytes32(s.data);
  return b;
}

Bytes channel_body(const Channel& c) {
  Bytes b;
  Out o(b);
  o.u16(c.id);
  o.u16(c.schema_id);
  o.string(c.topic);
  o.string(c.message_encoding);
  o.string_map(c.metadata);
  return b;
}

std::uint32_t crc32_of(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0) {
  return static_cast<std::uint32_t>(::crc32(crc, p, static_cast<uInt>(n)));
}

}  // namespace

Writer::Writer(ByteSink& sink, WriterOptions options) : sink_(sink), options_(std::move(options)) {
  emit(Bytes(std::begin(kMagic), std::end(kMagic)));
  Bytes header;
  Out o(header);
  o.string(options_.profile);
  o.string(options_.library);
  emit_record(Opcode::header, header);
}

void Writer::emit(const Bytes& bytes) {
  sink_.write(bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void Writer::emit_record(Opcode op, const Bytes& body) { emit(record(op, body)); }

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const Bytes& data) {
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  emit_record(Opcode::schema, schema_body(s));
  schemas_.push_back(std::move(s));
  ++statistics_.schema_count;
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding, const StringMap& metadata) {
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, message_encoding,
            metadata};
  emit_record(Opcode::channel, channel_body(c));
  channels_.push_back(std::move(c));
  ++statistics_.channel_count;
  return channels_.back().id;
}

void Writer::add_metadata(const Metadata& metadata) {
  Bytes body;
  Out o(body);
  o.string(metadata.name);
  o.string_map(metadata.entries);
  const std::uint64_t at = offset_;
  emit_record(Opcode::metadata, body);
  metadata_indexes_.push_back({at, offset_ - at, metadata.name});
  ++statistics_.metadata_count;
}

void Writer::write(const Message& m) {
  if (closed_) throw std::logic_error("mcap: write after close");
  if (m.channel_id >= channels_.size()) throw std::logic_error("mcap: unknown channel");
  if (chunk_messages_ > 0 && m.log_time_ns >= chunk_start_ns_ + options_.chunk_span_ns) {
    close_chunk();
  }
  if (chunk_messages_ == 0) {
    chunk_start_ns_ = m.log_time_ns;
    chunk_end_ns_ = m.log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, m.log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, m.log_time_ns);
  chunk_index_[m.channel_id].emplace_back(m.log_time_ns, chunk_.size());
  // The record straight into the open chunk: opcode, length, then the fields.
  constexpr std::uint64_t kFieldsBytes = 2 + 4 + 8 + 8;
  Out o(chunk_);
  o.u8(static_cast<std::uint8_t>(Opcode::message));
  o.u64(kFieldsBytes + m.data.size());
  o.u16(m.channel_id);
  o.u32(m.sequence);
  o.u64(m.log_time_ns);
  o.u64(m.publish_time_ns);
  o.raw(m.data.data(), m.data.size());
  ++chunk_messages_;

  if (statistics_.message_count == 0) {
    statistics_.message_start_time_ns = m.log_time_ns;
    statistics_.message_end_time_ns = m.log_time_ns;
  }
  ++statistics_.message_count;
  statistics_.message_start_time_ns = std::min(statistics_.message_start_time_ns, m.log_time_ns);
  statistics_.message_end_time_ns = std::max(statistics_.message_end_time_ns, m.log_time_ns);
  ++statistics_.channel_message_counts[m.channel_id];
  if (chunk_.size() >= options_.chunk_bytes) close_chunk();
}

void Writer::close_chunk_if_older(std::uint64_t now_ns) {
  if (chunk_messages_ > 0 && now_ns >= chunk_start_ns_ + options_.chunk_span_ns) close_chunk();
}

void Writer::close_chunk() {
  if (chunk_messages_ == 0) return;
  Bytes stored;
  std::string compression;
  if (options_.compression == Compression::zstd) {
    compression = "zstd";
    stored.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n =
        ZSTD_compress(stored.data(), stored.size(), chunk_.data(), chunk_.size(), kZstdLevel);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    stored.resize(n);
  } else {
    stored = chunk_;
  }
  Bytes body;
  body.reserve(stored.size() + 64);
  Out o(body);
  o.u64(chunk_start_ns_);
  o.u64(chunk_end_ns_);
  o.u64(chunk_.size());
  o.u32(crc32_of(chunk_.data(), chunk_.size()));
  o.string(compression);
  o.u64(stored.size());
  o.raw(stored.data(), stored.size());

  ChunkIndex index;
  index.message_start_time_ns = chunk_start_ns_;
  index.message_end_time_ns = chunk_end_ns_;
  index.chunk_start_offset = offset_;
  index.compression = compression;
  index.compressed_size = stored.size();
  index.uncompressed_size = chunk_.size();
  emit_record(Opcode::chunk, body);
  index.chunk_length = offset_ - index.chunk_start_offset;

  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Bytes mi;
    Out m(mi);
    m.u16(channel);
    m.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      m.u64(time);
      m.u64(at);
    }
    index.message_index_offsets[channel] = offset_;
    emit_record(Opcode::message_index, mi);
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  chunk_messages_ = 0;
  sink_.sync();
}

void Writer::close() {
  if (closed_) return;
  close_chunk();
  closed_ = true;
  // The data section's CRC is optional (0: not computed); readers check
  // each chunk's own CRC instead.
  Bytes data_end;
  Out(data_end).u32(0);
  emit_record(Opcode::data_end, data_end);

  // The summary: groups of one opcode each, and where each group starts.
  const std::uint64_t summary_start = offset_;
  Bytes summary;
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](Opcode op, const std::vector<Bytes>& bodies) {
    if (bodies.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const Bytes& b : bodies) {
      const Bytes r = record(op, b);
      summary.insert(summary.end(), r.begin(), r.end());
    }
    groups.push_back({op, start, summary_start + summary.size() - start});
  };
  std::vector<Bytes> bodies;
  for (const Schema& s : schemas_) bodies.push_back(schema_body(s));
  group(Opcode::schema, bodies);
  bodies.clear();
  for (const Channel& c : channels_) bodies.push_back(channel_body(c));
  group(Opcode::channel, bodies);
  bodies.clear();
  {
    Bytes b;
    Out o(b);
    const Statistics& s = statistics_;
    o.u64(s.message_count);
    o.u16(s.schema_count);
    o.u32(s.channel_count);
    o.u32(s.attachment_count);
    o.u32(s.metadata_count);
    o.u32(s.chunk_count);
    o.u64(s.message_start_time_ns);
    o.u64(s.message_end_time_ns);
    Bytes counts;
    Out c(counts);
    for (const auto& [channel, n] : s.channel_message_counts) {
      c.u16(channel);
      c.u64(n);
    }
    o.bytes32(counts);
    group(Opcode::statistics, {b});
  }
  for (const ChunkIndex& ci : chunk_indexes_) {
    Bytes b;
    Out o(b);
    o.u64(ci.message_start_time_ns);
    o.u64(ci.message_end_time_ns);
    o.u64(ci.chunk_start_offset);
    o.u64(ci.chunk_length);
    Bytes offsets;
    Out m(offsets);
    for (const auto& [channel, at] : ci.message_index_offsets) {
      m.u16(channel);
      m.u64(at);
    }
    o.bytes32(offsets);
    o.u64(ci.message_index_length);
    o.string(ci.compression);
    o.u64(ci.compressed_size);
    o.u64(ci.uncompressed_size);
    bodies.push_back(std::move(b));
  }
  group(Opcode::chunk_index, bodies);
  bodies.clear();
  for (const MetadataIndex& mi : metadata_indexes_) {
    Bytes b;
    Out o(b);
    o.u64(mi.offset);
    o.u64(mi.length);
    o.string(mi.name);
    bodies.push_back(std::move(b));
  }
  group(Opcode::metadata_index, bodies);

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    Bytes b;
    Out o(b);
    o.u8(static_cast<std::uint8_t>(g.op));
    o.u64(g.start);
    o.u64(g.length);
    const Bytes r = record(Opcode::summary_offset, b);
    summary.insert(summary.end(), r.begin(), r.end());
  }
  // The footer's CRC covers the summary and the footer up to the CRC itself.
  Bytes footer;
  Out f(footer);
  f.u8(static_cast<std::uint8_t>(Opcode::footer));
  f.u64(8 + 8 + 4);
  f.u64(summary_start);
  f.u64(summary_offset_start);
  std::uint32_t crc = crc32_of(summary.data(), summary.size());
  crc = crc32_of(footer.data(), footer.size(), crc);
  f.u32(crc);
  summary.insert(summary.end(), footer.begin(), footer.end());
  summary.insert(summary.end(), std::begin(kMagic), std::end(kMagic));
  emit(summary);
  sink_.sync();
}

}  // namespace ddsbot::mcap
