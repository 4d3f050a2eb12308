// A streaming MCAP writer: messages go into chunks (closed at a size or a
// time span, compressed with zstd), each followed by its message indexes;
// close() adds the summary (schemas, channels, statistics, chunk and
// metadata indexes, summary offsets) and the footer. What a crash leaves is
// every chunk closed before it: readable, and `recover` adds the summary.
// Memory is one open chunk and one index entry per chunk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddsbot_mcap/records.hpp"

namespace ddsbot::mcap {

// Where the file's bytes go. `sync` asks for what was written to be durable
// (a closed chunk); a sink that cannot write throws.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const std::uint8_t* data, std::size_t size) = 0;
  virtual void sync() {}
};

// An in-memory sink, for tests and for building a file whole.
class BufferSink final : public ByteSink {
 public:
  void write(const std::uint8_t* data, std::size_t size) override {
    bytes.insert(bytes.end(), data, data + size);
  }
  Bytes bytes;
};

enum class Compression { none, zstd };

struct WriterOptions {
  Compression compression = Compression::zstd;
  std::size_t chunk_bytes = 1 << 20;             // uncompressed records per chunk, at most about
  std::uint64_t chunk_span_ns = 1'000'000'000;  // log time a chunk may span
  std::string profile;                          // the header's profile ("" : none)
  std::string library = "ddsbot";
};

class Writer {
 public:
  // Writes the magic and the header at once.
  Writer(ByteSink& sink, WriterOptions options);
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Written at once, outside any chunk, so that a cut file still has them.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const Bytes& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const StringMap& metadata = {});
  void add_metadata(const Metadata& metadata);

  void write(const Message& message);
  // Closes the open chunk if it spans `span` of log time by `now_ns` (for a
  // quiet stream: a chunk must not stay open for long).
  void close_chunk_if_older(std::uint64_t now_ns);
  void close_chunk();
  // The open chunk, the data end, the summary, the footer. Idempotent.
  void close();

  const Statistics& statistics() const { return statistics_; }
  std::uint64_t bytes_written() const { return offset_; }

 private:
  void emit(const Bytes& bytes);
  void emit_record(Opcode op, const Bytes& body);

  ByteSink& sink_;
  WriterOptions options_;
  std::uint64_t offset_ = 0;
  bool closed_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  struct MetadataIndex {
    std::uint64_t offset, length;
    std::string name;
  };
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics statistics_;
  // The open chunk.
  Bytes chunk_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::size_t chunk_messages_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
};

}  // namespace ddsbot::mcap
