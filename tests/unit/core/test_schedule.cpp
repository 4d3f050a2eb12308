// The scenario schedule: segments back to back, each evaluated on its local
// time; after the end, a body stop.
#include <gtest/gtest.h>

#include <vector>

#include "ddsbot_core/schedule.hpp"

namespace {

using ddsbot::core::Schedule;
using ddsbot::core::ScheduledReference;
using ddsbot::core::Segment;
using ddsbot::core::SegmentKind;

Segment seg(SegmentKind kind, double duration_s) {
  Segment s;
  s.kind = kind;
  s.duration_s = duration_s;
  return s;
}

// hold [0,1) 0.5 rad/s | step [1,3) 1 rad/s | ramp [3,5) 0 -> 2 | square [5,7)
// period 1, high 1.5 / low -0.5 | straight [7,8) 0.03 m/s | arc [8,9) 0.03, 0.3 |
// spin [9,10) 0.5 | stop [10,11). Total 11 s. All boundaries are integers, so
// they are exact in binary.
Schedule make_schedule() {
  std::vector<Segment> s;
  Segment hold = seg(SegmentKind::hold, 1.0);
  hold.velocity_rad_s = 0.5;
  s.push_back(hold);
  Segment step = seg(SegmentKind::step, 2.0);
  step.velocity_rad_s = 1.0;
  s.push_back(step);
  Segment ramp = seg(SegmentKind::ramp, 2.0);
  ramp.from_rad_s = 0.0;
  ramp.to_rad_s = 2.0;
  s.push_back(ramp);
  Segment square = seg(SegmentKind::square, 2.0);
  square.period_s = 1.0;
  square.high_rad_s = 1.5;
  square.low_rad_s = -0.5;
  s.push_back(square);
  Segment straight = seg(SegmentKind::straight, 1.0);
  straight.speed_m_s = 0.03;
  s.push_back(straight);
  Segment arc = seg(SegmentKind::arc, 1.0);
  arc.speed_m_s = 0.03;
  arc.angular_rad_s = 0.3;
  s.push_back(arc);
  Segment spin = seg(SegmentKind::spin, 1.0);
  spin.angular_rad_s = 0.5;
  spin.speed_m_s = 0.07;  // must be ignored: a spin does not translate
  s.push_back(spin);
  s.push_back(seg(SegmentKind::stop, 1.0));
  return Schedule(s);
}

void expect_wheels(const ScheduledReference& ref, int index, double rad_s) {
  EXPECT_FALSE(ref.is_body);
  EXPECT_EQ(ref.segment_index, index);
  EXPECT_NEAR(ref.wheel_rad_s, rad_s, 1e-12);
}

void expect_body(const ScheduledReference& ref, int index, double v, double w) {
  EXPECT_TRUE(ref.is_body);
  EXPECT_EQ(ref.segment_index, index);
  EXPECT_DOUBLE_EQ(ref.twist.linear_m_s, v);
  EXPECT_DOUBLE_EQ(ref.twist.angular_rad_s, w);
}

TEST(Schedule, DurationIsTheSumOfSegments) {
  EXPECT_DOUBLE_EQ(make_schedule().duration_s(), 11.0);  // 1+2+2+2+1+1+1+1
}

TEST(Schedule, HoldAndStepAreConstantWheelSetpoints) {
  const Schedule s = make_schedule();
  expect_wheels(s.at(0.0), 0, 0.5);
  expect_wheels(s.at(0.999), 0, 0.5);
  expect_wheels(s.at(1.0), 1, 1.0);  // a boundary belongs to the next segment
  expect_wheels(s.at(2.999), 1, 1.0);
}

TEST(Schedule, RampInterpolatesLinearly) {
  const Schedule s = make_schedule();
  expect_wheels(s.at(3.0), 2, 0.0);  // start: from
  expect_wheels(s.at(4.0), 2, 1.0);  // midpoint: 0 + (2 - 0)*1/2 = 1
  expect_wheels(s.at(3.5), 2, 0.5);  // quarter: 2*0.5/2 = 0.5
  // Just before the end: 2*(4.999 - 3)/2 = 1.999 (4.999 - 3 carries ~1e-15 rounding).
  expect_wheels(s.at(4.999), 2, 1.999);
}

TEST(Schedule, SquareWaveIsHighForTheFirstHalfOfEachPeriod) {
  const Schedule s = make_schedule();
  expect_wheels(s.at(5.0), 3, 1.5);   // local 0: high
  expect_wheels(s.at(5.25), 3, 1.5);  // local 0.25 < 0.5: high
  expect_wheels(s.at(5.5), 3, -0.5);  // local 0.5: second half, low
  expect_wheels(s.at(5.75), 3, -0.5);
  expect_wheels(s.at(6.0), 3, 1.5);  // second period, local phase 0: high
  expect_wheels(s.at(6.25), 3, 1.5);
  expect_wheels(s.at(6.75), 3, -0.5);
}

TEST(Schedule, PathSegmentsGiveBodyTwists) {
  const Schedule s = make_schedule();
  expect_body(s.at(7.0), 4, 0.03, 0.0);  // straight
  expect_body(s.at(7.5), 4, 0.03, 0.0);
  expect_body(s.at(8.5), 5, 0.03, 0.3);  // arc
  expect_body(s.at(9.5), 6, 0.0, 0.5);   // spin: no forward speed, even if one is set
  expect_body(s.at(10.5), 7, 0.0, 0.0);  // stop
}

TEST(Schedule, AfterTheEndTheRobotIsToldToStop) {
  const Schedule s = make_schedule();
  expect_body(s.at(11.0), -1, 0.0, 0.0);
  expect_body(s.at(100.0), -1, 0.0, 0.0);
  // Before the start too (no segment): body stop.
  expect_body(s.at(-1.0), -1, 0.0, 0.0);
}

TEST(Schedule, EmptyScheduleAlwaysStops) {
  const Schedule s({});
  EXPECT_EQ(s.duration_s(), 0.0);
  expect_body(s.at(0.0), -1, 0.0, 0.0);
}

}  // namespace

namespace {

TEST(Schedule, AVoltageSegmentGivesBothWheelsThatVoltageOpenLoop) {
  // Course §3.3: 0 V for [0, 1), 3 V for [1, 3).
  Segment rest = seg(SegmentKind::voltage, 1.0);
  Segment on = seg(SegmentKind::voltage, 2.0);
  on.voltage_v = 3.0;
  const Schedule s({rest, on});
  const ScheduledReference before = s.at(0.99);
  EXPECT_FALSE(before.is_body);
  EXPECT_TRUE(before.is_voltage);
  EXPECT_EQ(before.voltage_v, 0.0);
  const ScheduledReference during = s.at(1.0);
  EXPECT_TRUE(during.is_voltage);
  EXPECT_EQ(during.voltage_v, 3.0);
  EXPECT_EQ(during.segment_index, 1);
  // After the end the robot is told to stop, a speed of 0, not a voltage.
  EXPECT_FALSE(s.at(3.0).is_voltage);
  EXPECT_TRUE(s.at(3.0).is_body);
}

}  // namespace
