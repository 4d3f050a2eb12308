// LineSplitter: a byte stream to lines, whatever the chunk boundaries.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "launch/child_process.hpp"

namespace {

using ddsbot::launcher::LineSplitter;
using Lines = std::vector<std::string>;

Lines feed(LineSplitter& s, const std::string& chunk) { return s.feed(chunk.data(), chunk.size()); }

TEST(LineSplitter, SplitsCompleteLines) {
  LineSplitter s;
  EXPECT_EQ(feed(s, "one\ntwo\n"), (Lines{"one", "two"}));
  EXPECT_EQ(s.flush(), "");
}

TEST(LineSplitter, JoinsALineSplitAcrossChunks) {
  LineSplitter s;
  EXPECT_EQ(feed(s, "ab"), Lines{});
  EXPECT_EQ(feed(s, "c\nde"), Lines{"abc"});
  EXPECT_EQ(feed(s, "f\n\ng"), (Lines{"def", ""}));  // an empty line is a line
  EXPECT_EQ(s.flush(), "g");                         // partial last line at end of stream
  EXPECT_EQ(s.flush(), "");                          // flushed once only
}

TEST(LineSplitter, ByteByByteGivesTheSameLines) {
  const std::string text = "plant: ready\ncontroller_left: tick 1\nlast";
  LineSplitter s;
  Lines lines;
  for (char c : text) {
    for (std::string& line : s.feed(&c, 1)) lines.push_back(line);
  }
  EXPECT_EQ(lines, (Lines{"plant: ready", "controller_left: tick 1"}));
  EXPECT_EQ(s.flush(), "last");
}

TEST(LineSplitter, NewlineAtChunkStartEndsThePreviousChunksLine) {
  LineSplitter s;
  EXPECT_EQ(feed(s, "abc"), Lines{});
  EXPECT_EQ(feed(s, "\n"), Lines{"abc"});
  EXPECT_EQ(feed(s, ""), Lines{});
  EXPECT_EQ(s.flush(), "");
}

TEST(LineSplitter, KeepsEmbeddedNulBytes) {
  LineSplitter s;
  const char data[] = {'a', '\0', 'b', '\n'};
  const Lines lines = s.feed(data, sizeof data);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], std::string("a\0b", 3));
}

}  // namespace
