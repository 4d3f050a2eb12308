// A run's id: its DDS partition, checked where it is given.
#include <gtest/gtest.h>

#include <string>

#include "ddsbot_node/run_id.hpp"

namespace {

TEST(RunId, NamesAPartitionAndIsChecked) {
  const std::string id = ddsbot::new_run_id();
  EXPECT_EQ(ddsbot::check_run_id(id), "") << id;
  EXPECT_NE(ddsbot::new_run_id(), id);  // four random hex digits apart, at least
  EXPECT_EQ(ddsbot::partition_of("abc"), "ddsbot-run-abc");
  EXPECT_EQ(ddsbot::partition_of(""), "");  // services started by hand
  EXPECT_NE(ddsbot::check_run_id("a b"), "");
  EXPECT_NE(ddsbot::check_run_id(std::string(65, 'a')), "");
}

}  // namespace
