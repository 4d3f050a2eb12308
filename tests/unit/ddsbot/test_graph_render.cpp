// ddsbot graph's renderings, on a graph written out by hand.
#include <gtest/gtest.h>

#include "commands/graph.hpp"

namespace ddsbot::launcher {
namespace {

// A clock writing a state two services read, one of which writes a command
// the clock reads; and a topic read that nobody writes.
std::vector<ServiceTopics> small_graph() {
  return {
      ServiceTopics{"clock", "prog-a", true, {"cmd"}, {"state"}},
      ServiceTopics{"ctl", "prog-b", false, {"state", "orphan"}, {"cmd"}},
      ServiceTopics{"log", "prog-c", false, {"state"}, {}},
  };
}

TEST(GraphRender, TextListsEachTopicSortedWithItsWritersAndReaders) {
  EXPECT_EQ(graph_text(small_graph()),
            "cmd\n"
            "  written by ctl\n"
            "  read by    clock\n"
            "orphan\n"
            "  written by no one in this mode\n"
            "  read by    ctl\n"
            "state\n"
            "  written by clock\n"
            "  read by    ctl, log\n");
}

TEST(GraphRender, DotHasAnEdgePerWriteAndReadAndMarksTheClockAndTheOrphan) {
  const std::string dot = graph_dot(small_graph(), "t.yaml, mode simulated");
  const auto has = [&](const std::string& line) {
    return dot.find("  " + line + "\n") != std::string::npos;
  };
  EXPECT_TRUE(has("\"clock\" -> \"state\";")) << dot;
  EXPECT_TRUE(has("\"state\" -> \"ctl\";")) << dot;
  EXPECT_TRUE(has("\"state\" -> \"log\";")) << dot;
  EXPECT_TRUE(has("\"ctl\" -> \"cmd\";")) << dot;
  EXPECT_TRUE(has("\"cmd\" -> \"clock\";")) << dot;
  EXPECT_TRUE(has("\"orphan\" -> \"ctl\";")) << dot;
  EXPECT_TRUE(has("\"orphan\" [shape=ellipse, style=dashed];")) << dot;
  EXPECT_TRUE(has("\"state\" [shape=ellipse];")) << dot;
  EXPECT_TRUE(has("label=\"t.yaml, mode simulated\";")) << dot;
  // 2 writes (clock: state, ctl: cmd) + 4 reads (clock: cmd; ctl: state,
  // orphan; log: state) = 6 edges, nothing more.
  std::size_t edges = 0;
  for (std::size_t at = dot.find(" -> "); at != std::string::npos; at = dot.find(" -> ", at + 1)) {
    ++edges;
  }
  EXPECT_EQ(edges, 6u) << dot;
  EXPECT_NE(dot.find("peripheries=2, label=\"clock\\nprog-a\\n(clock)\""), std::string::npos) << dot;
  EXPECT_EQ(dot.find("\"ctl\" [shape=box, style=filled, fillcolor=\"#dde8f5\", peripheries"),
            std::string::npos)
      << dot;
}

}  // namespace
}  // namespace ddsbot::launcher
