#include "ddsbot_mcap/reader.hpp"

#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "bytes.hpp"

namespace ddsbot::mcap {

using detail::In;

namespace {

// A record or a decompressed chunk larger than this is not one ddsbot (or a
// sane writer) made: refused before allocating it.
constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 30;

struct Cut {
  std::string why;
};

Schema parse_schema(In in) {
  Schema s;
  s.id = in.u16();
  s.name = in.string();
  s.encoding = in.string();
  s.data = in.bytes32();
  return s;
}

Channel parse_channel(In in) {
  Channel c;
  c.id = in.u16();
  c.schema_id = in.u16();
  c.topic = in.string();
  c.message_encoding = in.string();
  c.metadata = in.string_map();
  return c;
}

Message parse_message(In in) {
  Message m;
  m.channel_id = in.u16();
  m.sequence = in.u32();
  m.log_time_ns = in.u64();
  m.publish_time_ns = in.u64();
  m.data = in.bytes(in.left());
  return m;
}

class FileReader {
 public:
  FileReader(const std::string& path, Visitor& visitor, ReadOptions options)
      : path_(path), visitor_(visitor), options_(options), in_(path, std::ios::binary) {
    if (!in_) throw FormatError(path, 0, "cannot open it");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
    in_.seekg(0);
  }

  ReadReport run() {
    if (size_ == 0) throw FormatError(path_, 0, "the file is empty: not an MCAP file");
    std::uint8_t magic[8];
    if (size_ < 8 || !read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) {
      throw FormatError(path_, 0, "no MCAP magic at its start: not an MCAP file");
    }
    at_ = 8;
    bool first = true;
    bool summary = false;
    while (true) {
      const std::uint64_t record_at = at_;
      if (size_ - at_ < 9) {
        return stop(record_at, size_ == at_ ? "the file ends without its footer"
                                            : "the file ends inside a record's header");
      }
      std::uint8_t head[9];
      read(head, 9);
      In h(head, 9);
      const auto op = static_cast<Opcode>(h.u8());
      const std::uint64_t length = h.u64();
      if (first && op != Opcode::header) {
        throw FormatError(path_, record_at, "the first record is not MCAP's header");
      }
      first = false;
      if (length > kMaxRecordBytes) {
        if (size_ - at_ - 9 < length) return stop(record_at, "a record runs past the end of the file");
        throw FormatError(path_, record_at, "a record of " + std::to_string(length) +
                                                " bytes: not a file ddsbot reads");
      }
      if (size_ - at_ - 9 < length) return stop(record_at, "a record runs past the end of the file");
      body_.resize(length);
      read(body_.data(), length);
      at_ += 9 + length;
      try {
        if (op == Opcode::footer) {
          std::uint8_t tail[8];
          if (size_ - at_ < 8) return stop(at_, "the file ends inside its closing magic");
          if (!read(tail, 8) || std::memcmp(tail, kMagic, 8) != 0) {
            throw FormatError(path_, at_, "no MCAP magic after the footer");
          }
          report_.complete = true;
          report_.whole_bytes = at_ + 8;
          return report_;
        }
        if (op == Opcode::data_end) summary = true;  // what follows repeats the data's schemas
        if (!summary) dispatch(op, In(body_.data(), body_.size()), record_at);
      } catch (const FormatError&) {
        throw;
      } catch (const std::exception& e) {
        throw FormatError(path_, record_at, e.what());
      }
      report_.whole_bytes = at_;
    }
  }

 private:
  ReadReport stop(std::uint64_t at, const std::string& why) {
    if (!options_.allow_cut) {
      throw FormatError(path_, at, why + " (a cut recording: `ddsbot recover FILE` rewrites it whole)");
    }
    report_.cut = why;
    report_.whole_bytes = at;
    return report_;
  }

  bool read(std::uint8_t* p, std::uint64_t n) {
    in_.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n));
    return static_cast<std::uint64_t>(in_.gcount()) == n;
  }

  void dispatch(Opcode op, In in, std::uint64_t at) {
    switch (op) {
      case Opcode::header: {
        const std::string profile = in.string();
        visitor_.on_header(profile, in.string());
        break;
      }
      case Opcode::schema: visitor_.on_schema(parse_schema(in)); break;
      case Opcode::channel: visitor_.on_channel(parse_channel(in)); break;
      case Opcode::message:
        ++report_.messages;
        visitor_.on_message(parse_message(in));
        break;
      case Opcode::metadata: {
        Metadata m;
        m.name = in.string();
        m.entries = in.string_map();
        visitor_.on_metadata(m);
        break;
      }
      case Opcode::chunk: chunk(in, at); break;
      default: break;  // indexes, attachments, unknown records: not needed front to back
    }
  }

  void chunk(In in, std::uint64_t at) {
    in.u64();  // message start time
    in.u64();  // message end time
    const std::uint64_t uncompressed_size = in.u64();
    const std::uint32_t crc = in.u32();
    const std::string compression = in.string();
    const std::uint64_t stored_size = in.u64();
    In stored = in.sub(stored_size, "chunk's records");
    if (uncompressed_size > kMaxRecordBytes) {
      throw FormatError(path_, at, "a chunk of " + std::to_string(uncompressed_size) + " bytes");
    }
    Bytes plain;
    if (compression.empty()) {
      plain.assign(stored.here(), stored.here() + stored.left());
    } else if (compression == "zstd") {
      plain.resize(uncompressed_size);
      const std::size_t n =
          ZSTD_decompress(plain.data(), plain.size(), stored.here(), stored.left());
      if (ZSTD_isError(n) || n != uncompressed_size) {
        throw FormatError(path_, at, std::string("a zstd chunk does not decompress: ") +
                                         (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "wrong size"));
      }
    } else {
      throw FormatError(path_, at, "a chunk compressed with '" + compression +
                                       "', which this reader does not read (zstd or none)");
    }
    if (plain.size() != uncompressed_size) throw FormatError(path_, at, "a chunk of the wrong size");
    if (crc != 0 &&
        static_cast<std::uint32_t>(::crc32(0, plain.data(), static_cast<uInt>(plain.size()))) != crc) {
      throw FormatError(path_, at, "a chunk whose CRC does not match: the file is damaged");
    }
    ++report_.chunks;
    In records(plain.data(), plain.size());
    while (!records.done()) {
      const auto op = static_cast<Opcode>(records.u8());
      const std::uint64_t length = records.u64();
      In body = records.sub(length, "record in a chunk");
      if (op == Opcode::schema || op == Opcode::channel || op == Opcode::message) {
        dispatch(op, body, at);
      }
    }
  }

  std::string path_;
  Visitor& visitor_;
  ReadOptions options_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t at_ = 0;
  Bytes body_;
  ReadReport report_;
};

}  // namespace

FormatError::FormatError(const std::string& path, std::uint64_t offset, const std::string& what)
    : std::runtime_error(path + ": at byte " + std::to_string(offset) + ": " + what),
      offset_(offset) {}

ReadReport read_file(const std::string& path, Visitor& visitor, ReadOptions options) {
  return FileReader(path, visitor, options).run();
}

bool looks_like_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in.gcount() == 8 && std::memcmp(magic, kMagic, 8) == 0;
}

}  // namespace ddsbot::mcap
