// Reads an MCAP file front to back, as a stream: the records of the data
// section, chunks decompressed and their CRC checked, handed to a visitor in
// file order. A file cut short (the writer was killed) reads up to its last
// whole record when the caller allows it; anything that is not MCAP is an
// error naming the file and the byte offset.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "ddsbot_mcap/records.hpp"

namespace ddsbot::mcap {

class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& path, std::uint64_t offset, const std::string& what);
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

class Visitor {
 public:
  virtual ~Visitor() = default;
  virtual void on_header(const std::string& /*profile*/, const std::string& /*library*/) {}
  virtual void on_schema(const Schema& /*schema*/) {}
  virtual void on_channel(const Channel& /*channel*/) {}
  virtual void on_message(const Message& /*message*/) {}
  virtual void on_metadata(const Metadata& /*metadata*/) {}
};

struct ReadOptions {
  bool allow_cut = false;  // a file without its end: read what is whole, say where it ends
};

struct ReadReport {
  bool complete = false;         // footer and closing magic found
  std::uint64_t whole_bytes = 0;  // the data read ends here (the cut, for a cut file)
  std::string cut;               // why reading stopped early, "" for a complete file
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
};

// Throws FormatError for what is not MCAP (and for a cut file unless allowed).
ReadReport read_file(const std::string& path, Visitor& visitor, ReadOptions options = {});

// True when the file starts with MCAP's magic (a quick test of what a path holds).
bool looks_like_mcap(const std::string& path);

}  // namespace ddsbot::mcap
