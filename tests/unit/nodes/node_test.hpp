// What the node tests share: a NodeIo on a TestBus, and messages built by
// hand (the numbers in them are the tests' own, derived in their comments).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/test_bus.hpp"
#include "msg/Wheel.h"

namespace ddsbot::testing {

constexpr double kTwoPi = 6.283185307179586;
constexpr std::int64_t kMs = 1'000'000;

inline NodeIo test_io(TestBus& bus, const std::string& name = "node") {
  ServiceContext context;
  context.name = name;
  return NodeIo(bus, context);
}

// A time for react(): the nodes here compute from stamps, so any will do.
inline Node::Clock::time_point at(std::int64_t ns) {
  return Node::Clock::time_point(std::chrono::nanoseconds(ns));
}

inline msg::WheelState wheel_state(std::uint64_t seq, std::int64_t stamp_ns, std::int64_t counts,
                                   int counts_per_rev = 3200) {
  msg::WheelState state;
  state.header().seq(seq);
  state.header().stamp_ns(stamp_ns);
  state.counts(counts);
  state.position_rad(static_cast<double>(counts) * kTwoPi / counts_per_rev);
  state.last_edge_stamp_ns(stamp_ns);
  state.last_edge_counts(counts);
  return state;
}

inline msg::WheelSetpoint wheel_setpoint(double rad_s, std::int64_t stamp_ns, std::uint64_t seq = 0) {
  msg::WheelSetpoint setpoint;
  setpoint.header().seq(seq);
  setpoint.header().stamp_ns(stamp_ns);
  setpoint.velocity_rad_s(rad_s);
  return setpoint;
}

inline msg::WheelCommand wheel_command(std::uint64_t state_seq, std::int64_t stamp_ns, double volts) {
  msg::WheelCommand command;
  command.header().seq(state_seq);
  command.header().stamp_ns(stamp_ns);
  command.state_seq(state_seq);
  command.voltage_v(volts);
  return command;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ddsbot::testing
