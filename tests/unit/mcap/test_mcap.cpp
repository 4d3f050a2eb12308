// The MCAP writer and reader against the format's specification, worked by
// hand (mcap.dev/spec: little-endian fields, u32-prefixed strings, records
// of opcode u8 + length u64), and against cut, damaged and foreign files.
// The independent check, @mcap/core reading the recorder's files, is
// tests/mcap_reader.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ddsbot_mcap/reader.hpp"
#include "ddsbot_mcap/writer.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace ddsbot::mcap;

std::uint64_t u64_at(const Bytes& b, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}
struct Collected : Visitor {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Message> messages;
  std::vector<Metadata> metadata;
  std::string library;
  void on_header(const std::string&, const std::string& l) override { library = l; }
  void on_schema(const Schema& s) override { schemas.push_back(s); }
  void on_channel(const Channel& c) override { channels.push_back(c); }
  void on_message(const Message& m) override { messages.push_back(m); }
  void on_metadata(const Metadata& m) override { metadata.push_back(m); }
};

std::string save(const Bytes& bytes, const std::string& name) {
  const std::string path = ddsbot::testing::scratch_dir("mcap") + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

Message message(std::uint16_t channel, std::uint32_t seq, std::uint64_t t, Bytes data) {
  return Message{channel, seq, t, t + 1, std::move(data)};
}

// A small file: one schema, one channel, `n` messages 1 ms apart.
Bytes small_file(WriterOptions options, int n) {
  BufferSink sink;
  Writer w(sink, options);
  const std::uint16_t schema = w.add_schema("ddsbot::msg::T", "omgidl", {'s', 't'});
  const std::uint16_t channel = w.add_channel(schema, "ddsbot/t", "cdr", {{"k", "v"}});
  for (int i = 0; i < n; ++i) {
    w.write(message(channel, static_cast<std::uint32_t>(i), 1'000'000u * static_cast<unsigned>(i),
                    {static_cast<std::uint8_t>(i), 0xAB}));
  }
  w.add_metadata({"ddsbot.run", {{"run_id", "r1"}}});
  w.close();
  return sink.bytes;
}

TEST(McapWriter, StartsWithTheMagicAndTheHeaderRecord) {
  BufferSink sink;
  Writer w(sink, WriterOptions{});
  // 8 magic bytes; then opcode 0x01, length 4 + 0 (profile "") + 4 + 6
  // ("ddsbot") = 14 as a u64, then the two strings.
  const Bytes expected = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n', 0x01, 14, 0, 0, 0, 0, 0, 0, 0,
                          0, 0, 0, 0, 6, 0, 0, 0, 'd', 'd', 's', 'b', 'o', 't'};
  EXPECT_EQ(sink.bytes, expected);
}

TEST(McapWriter, ASchemaAndAChannelAreWrittenAtOnceAsTheSpecLaysThemOut) {
  BufferSink sink;
  Writer w(sink, WriterOptions{});
  const std::size_t start = sink.bytes.size();
  EXPECT_EQ(w.add_schema("A", "omgidl", {'x'}), 1);  // schema ids start at 1
  // Schema: id u16 (1), name "A" (4+1), encoding "omgidl" (4+6), data (4+1):
  // 2 + 5 + 10 + 5 = 22 bytes of body.
  const Bytes schema(sink.bytes.begin() + static_cast<long>(start), sink.bytes.end());
  ASSERT_EQ(schema.size(), 9u + 22u);
  EXPECT_EQ(schema[0], 0x03);
  EXPECT_EQ(u64_at(schema, 1), 22u);
  EXPECT_EQ(schema[9], 1);
  EXPECT_EQ(schema[10], 0);
  const std::size_t at = sink.bytes.size();
  EXPECT_EQ(w.add_channel(1, "t", "cdr"), 0);
  // Channel: id u16, schema id u16, topic "t" (4+1), encoding "cdr" (4+3),
  // metadata: an empty map, its u32 byte length 0: 2 + 2 + 5 + 7 + 4 = 20.
  EXPECT_EQ(sink.bytes[at], 0x04);
  EXPECT_EQ(u64_at(sink.bytes, at + 1), 20u);
}

TEST(McapWriter, ARoundTripKeepsEveryRecord) {
  for (Compression c : {Compression::none, Compression::zstd}) {
    WriterOptions options;
    options.compression = c;
    const std::string path = save(small_file(options, 50), "round.mcap");
    Collected got;
    const ReadReport report = read_file(path, got);
    EXPECT_TRUE(report.complete);
    EXPECT_EQ(report.messages, 50u);
    EXPECT_EQ(report.chunks, 1u);  // 50 ms of messages: one chunk (1 s, 1 MiB)
    ASSERT_EQ(got.schemas.size(), 1u);  // the summary's copies are not read again
    EXPECT_EQ(got.schemas[0].name, "ddsbot::msg::T");
    EXPECT_EQ(got.schemas[0].data, (Bytes{'s', 't'}));
    ASSERT_EQ(got.channels.size(), 1u);
    EXPECT_EQ(got.channels[0].topic, "ddsbot/t");
    EXPECT_EQ(got.channels[0].metadata.at("k"), "v");
    ASSERT_EQ(got.messages.size(), 50u);
    EXPECT_EQ(got.messages[7].sequence, 7u);
    EXPECT_EQ(got.messages[7].log_time_ns, 7'000'000u);
    EXPECT_EQ(got.messages[7].publish_time_ns, 7'000'001u);
    EXPECT_EQ(got.messages[7].data, (Bytes{7, 0xAB}));
    ASSERT_EQ(got.metadata.size(), 1u);
    EXPECT_EQ(got.metadata[0].entries.at("run_id"), "r1");
    EXPECT_EQ(got.library, "ddsbot");
  }
}

TEST(McapWriter, ChunksCloseAtTheirSizeOrTimeSpan) {
  WriterOptions by_size;
  by_size.chunk_bytes = 10 * 33;  // a message record is 9 + 22 + 2 = 33 bytes: 10 a chunk
  BufferSink a;
  {
    Writer w(a, by_size);
    const auto ch = w.add_channel(w.add_schema("T", "omgidl", {}), "t", "cdr");
    for (int i = 0; i < 95; ++i) w.write(message(ch, 0, static_cast<std::uint64_t>(i), {1, 2}));
    w.close();
    EXPECT_EQ(w.statistics().chunk_count, 10u);  // 9 full ones and the last 5
  }
  WriterOptions by_time;
  by_time.chunk_span_ns = 100;
  BufferSink b;
  Writer w(b, by_time);
  const auto ch = w.add_channel(w.add_schema("T", "omgidl", {}), "t", "cdr");
  for (std::uint64_t t = 0; t < 1000; t += 10) w.write(message(ch, 0, t, {1}));
  w.close();
  EXPECT_EQ(w.statistics().chunk_count, 10u);  // [0, 100), [100, 200), ... [900, 1000)
  EXPECT_EQ(w.statistics().message_count, 100u);
  EXPECT_EQ(w.statistics().message_end_time_ns, 990u);
}

TEST(McapWriter, TheFooterPointsAtTheSummaryAndItsCrcIsZlibs) {
  const Bytes file = small_file(WriterOptions{}, 20);
  // Footer: opcode, length 20, summary_start, summary_offset_start, crc,
  // then the 8 magic bytes: it starts 8 + 9 + 20 = 37 bytes from the end.
  const std::size_t footer = file.size() - 37;
  ASSERT_EQ(file[footer], 0x02);
  EXPECT_EQ(u64_at(file, footer + 1), 20u);
  const std::uint64_t summary_start = u64_at(file, footer + 9);
  const std::uint64_t offsets_start = u64_at(file, footer + 17);
  EXPECT_EQ(file[summary_start], 0x03);  // the summary's first group: the schemas
  EXPECT_EQ(file[offsets_start], 0x0E);  // the summary offsets
  // Written over summary start .. the footer's summary_offset_start field.
  const std::uint32_t crc = static_cast<std::uint32_t>(
      crc32(0, file.data() + summary_start, static_cast<uInt>(footer + 25 - summary_start)));
  std::uint32_t stored = 0;
  std::memcpy(&stored, file.data() + footer + 25, 4);
  EXPECT_EQ(stored, crc);
  EXPECT_EQ(std::memcmp(file.data() + file.size() - 8, kMagic, 8), 0);
}

TEST(McapReader, ACutFileReadsUpToItsLastWholeChunk) {
  WriterOptions options;
  options.chunk_span_ns = 10'000'000;  // 10 messages a chunk
  const Bytes whole = small_file(options, 100);
  // Every cut inside the file: never more messages than written, always in
  // whole chunks (a multiple of 10), and an error unless allowed.
  std::size_t last = 0;
  for (std::size_t cut = 8; cut < whole.size(); cut += 7) {
    const std::string path = save(Bytes(whole.begin(), whole.begin() + static_cast<long>(cut)), "cut.mcap");
    Collected got;
    const ReadReport r = read_file(path, got, ReadOptions{true});
    EXPECT_FALSE(r.complete);
    EXPECT_FALSE(r.cut.empty());
    EXPECT_LE(r.whole_bytes, cut);
    EXPECT_EQ(got.messages.size() % 10, 0u) << cut;
    EXPECT_GE(got.messages.size(), last);
    last = got.messages.size();
    Collected strict;
    EXPECT_THROW(read_file(path, strict), FormatError);
  }
  EXPECT_EQ(last, 100u);  // the last cuts fall in the summary: every chunk is whole
}

TEST(McapReader, WhatIsNotMcapIsRefusedNamingTheOffset) {
  const auto refusal = [](const Bytes& bytes, bool allow_cut = true) -> std::string {
    Collected got;
    try {
      read_file(save(bytes, "bad.mcap"), got, ReadOptions{allow_cut});
    } catch (const FormatError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refusal({}).find("at byte 0: the file is empty"), std::string::npos);
  EXPECT_NE(refusal({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0}).find("at byte 0: no MCAP magic"),
            std::string::npos);
  std::mt19937 random(7);
  Bytes garbage(4096);
  for (auto& b : garbage) b = static_cast<std::uint8_t>(random());
  EXPECT_NE(refusal(garbage).find("no MCAP magic"), std::string::npos);
  // The magic, then garbage: the first record must be the header.
  Bytes magic_then_garbage(std::begin(kMagic), std::end(kMagic));
  magic_then_garbage.insert(magic_then_garbage.end(), garbage.begin(), garbage.end());
  magic_then_garbage[8] = 0x05;
  EXPECT_NE(refusal(magic_then_garbage).find("at byte 8: the first record is not MCAP's header"),
            std::string::npos);
  // A byte of a chunk's compressed records flipped: zstd or the CRC says so.
  WriterOptions options;
  Bytes damaged = small_file(options, 200);
  damaged[damaged.size() / 3] ^= 0x40;
  EXPECT_NE(refusal(damaged), "");
  // A record that claims more bytes than a file ddsbot writes.
  Bytes huge = small_file(options, 1);
  const std::size_t header_end = 8 + 9 + 14;
  huge[header_end] = 0x03;
  for (std::size_t i = 0; i < 8; ++i) huge[header_end + 1 + i] = 0x7F;
  EXPECT_NE(refusal(huge, false).find("at byte 31: a record runs past the end"), std::string::npos);
}

}  // namespace
