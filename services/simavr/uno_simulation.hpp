// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated robot around the simulated Uno, on its own thread paced to
// the wall clock: the board runs the firmware, the core's plant model turns
// the motor pins' duty into wheel motion (the plant's own model), encoder
// edges go into the input pins at the cycles the wheels cross each count,
// the serial port is a pty, and scheduled faults happen to it all. It taps
// the firmware's telemetry to publish the true pose of each sample.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "avr_board.hpp"
#include "ddsbot_config/config.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/spsc_ring.hpp"
#include "ddsbot_protocol.h"
#include "pty_bridge.hpp"
#include "ddsbot_uno_link/stamp_mapper.hpp"

namespace ddsbot::simavr {

struct SimulationOptions {
  std::string elf;
  std::string port;  // the symlink the gateway opens
  core::RobotParams robot;
  core::SimulationParams simulation;
  config::SimavrSection simavr;
};

struct TruthSample {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  core::Pose2D pose;
};

class UnoSimulation {
 public:
  // Throws std::runtime_error at start-up (no ELF, no pty).
  UnoSimulation(const SimulationOptions& options, CsvTrace trace,
                eprosima::fastdds::dds::GuardCondition& wake);
  ~UnoSimulation();
  UnoSimulation(const UnoSimulation&) = delete;
  UnoSimulation& operator=(const UnoSimulation&) = delete;

  bool running() const { return running_.load(); }
  // Stops the simulation thread (the board and the pty stay until destruction).
  void stop();
  std::vector<TruthSample> take_truth();
  // After stop() only: the simulation thread's figures.
  std::vector<std::string> report() const;

 private:
  struct EdgeEvent {
    UnoSimulation* sim = nullptr;
    int wheel = 0;
    std::int64_t pin_counts = 0;
  };
  struct PoseAt {
    std::uint64_t cycle = 0;
    core::Pose2D pose;
  };
  static constexpr int kEdgeSlots = 32;
  static constexpr std::size_t kPoseHistory = 8192;

  static avr_cycle_count_t on_motor_step(avr_t* avr, avr_cycle_count_t when, void* param);
  static avr_cycle_count_t on_edge(avr_t* avr, avr_cycle_count_t when, void* param);
  static avr_cycle_count_t on_trace(avr_t* avr, avr_cycle_count_t when, void* param);
  static avr_cycle_count_t on_fault(avr_t* avr, avr_cycle_count_t when, void* param);

  void run();
  void raise_priority();
  void lower_priority_if_too_busy(double busy);
  // Further behind the wall clock than this, the board pauses (see run()).
  static constexpr std::chrono::milliseconds kMaxLag{2};
  void arm_timers();
  void step_motors(avr_cycle_count_t when);
  void schedule_edge(int wheel, std::int64_t pin_counts, avr_cycle_count_t at);
  void apply_fault(const config::Fault& fault, bool ending);
  void on_avr_byte(std::uint8_t byte);
  void on_host_byte(std::uint8_t byte);
  core::Pose2D pose_at(std::uint64_t cycle) const;
  void reset_board();

  SimulationOptions options_;
  std::uint64_t step_cycles_;
  AvrBoard board_;
  PtyBridge bridge_;
  core::DiffDrivePlant plant_;
  CsvTrace trace_;
  eprosima::fastdds::dds::GuardCondition& wake_;
  core::PerWheel<std::int64_t> robot_counts_;
  EdgeEvent edges_[2][kEdgeSlots];
  int next_edge_[2] = {0, 0};
  std::vector<PoseAt> poses_;
  std::size_t pose_next_ = 0;
  protocol::FrameDecoder avr_decoder_;
  protocol::FrameDecoder host_decoder_;
  gateway::StampMapper mapper_;
  std::uint8_t last_flags_ = 0;
  std::uint32_t last_command_seq_ = 0;
  struct FaultEvent {
    UnoSimulation* sim;
    config::Fault fault;
    bool ending;
    std::uint64_t due_cycle;  // simulated cycles since the start: resets do not move it
    bool done = false;
  };
  void arm(FaultEvent& event);
  std::vector<std::unique_ptr<FaultEvent>> fault_events_;
  std::mt19937 random_{20261214};
  // A reset must not happen inside a cycle timer (it clears the timer pool
  // simavr is walking): faults ask for one, the run loop does it.
  bool reset_pending_ = false;
  std::uint64_t resets_ = 0;
  std::uint64_t unplugs_ = 0;
  std::uint64_t garbage_bytes_ = 0;
  std::uint64_t edges_late_ = 0;  // more than one edge in a step: spread evenly
  bool real_time_ = false;        // the simulation thread runs at SCHED_FIFO
  core::LatencyHistogram lag_;
  std::uint64_t pauses_ = 0;                 // times it fell behind and paused
  std::chrono::steady_clock::duration paused_{};
  double busiest_ = 0.0;  // the largest share of a core over 100 simulated ms    // of each
                          // simulated millisecond's end behind the wall clock

  // From the real-time simulation thread to the node, without a lock.
  core::SpscRing<TruthSample, 4096> truth_;
  int truth_ready_ = -1;  // an eventfd the simulation thread writes when it pushed
  void relay();           // wakes the node for what arrived in truth_
  std::atomic<bool> running_{false};
  std::atomic<bool> stop_{false};
  std::thread relay_;
  std::thread thread_;
};

}  // namespace ddsbot::simavr
