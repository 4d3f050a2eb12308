// `ddsbot launch --rt`: SCHED_FIFO for the control path only, the clock one
// priority above it; CPUs and memory locking go to every service alike.
#include <gtest/gtest.h>

#include "launch/scheduling.hpp"

namespace {

using ddsbot::launcher::Scheduling;
using ddsbot::launcher::SchedulingRole;

TEST(Scheduling, RtGoesToTheControlPathAndTheClockOneAbove) {
  Scheduling rt;
  rt.fifo_priority = 20;
  rt.cpus = {1};
  rt.lock_memory = true;
  EXPECT_EQ(rt.for_role(SchedulingRole::clock).fifo_priority, 21);
  EXPECT_EQ(rt.for_role(SchedulingRole::control_path).fifo_priority, 20);
  EXPECT_EQ(rt.for_role(SchedulingRole::off_path).fifo_priority, 0);  // the normal scheduler
  for (SchedulingRole role :
       {SchedulingRole::clock, SchedulingRole::control_path, SchedulingRole::off_path}) {
    EXPECT_EQ(rt.for_role(role).cpus, std::vector<int>{1});
    EXPECT_TRUE(rt.for_role(role).lock_memory);
  }
  EXPECT_EQ(rt.describe(),
            "SCHED_FIFO priority 20 for the control path, 21 for the clock, CPUs 1, memory locked");
}

TEST(Scheduling, WithoutRtNoRoleGetsFifo) {
  const Scheduling normal;
  EXPECT_EQ(normal.for_role(SchedulingRole::clock).fifo_priority, 0);
  EXPECT_FALSE(normal.for_role(SchedulingRole::clock).any());
  EXPECT_EQ(normal.describe(), "normal scheduling");
}

}  // namespace
