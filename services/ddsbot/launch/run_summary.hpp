// The table printed at the end of a run. Pure: it is fed samples and
// timings, and formats them; the launcher's DDS monitor does the feeding.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::launcher {

// One scenario segment's last second (or last half, if shorter), where the
// wheels should have settled.
struct SettleWindow {
  int segment_number = 0;  // 1-based, as the scenario logs it
  std::string kind;
  double segment_start_s = 0.0;
  double start_s = 0.0;
  double end_s = 0.0;
  core::PerWheel<double> setpoint_rad_s;
  // Time-weighted: each velocity counts for the time it covers, so that
  // unevenly spaced samples (a firmware skipping deadlines) still give the
  // distance over the time.
  core::PerWheel<double> sum_rad;
  core::PerWheel<double> covered_s;
  core::PerWheel<std::size_t> samples;

  double mean_rad_s(core::Side side) const;
};

struct ProcessMemory {
  std::string service;
  long rss_kib = 0;        // resident at the end
  long early_rss_kib = 0;  // resident once a tenth of the run had passed (0: not seen)
  long peak_rss_kib = 0;   // high-water mark
};

// The serial link's health as the gateway last reported it (hardware mode).
struct LinkReport {
  std::string port;
  bool linked = false;
  std::string state;
  std::uint64_t frames_received = 0;
  std::uint64_t frames_lost = 0;
  std::uint64_t deadlines_missed = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t framing_errors = 0;
  std::uint64_t version_errors = 0;
  std::uint64_t reconnects = 0;
  double outage_s = 0.0;  // down this long at the last report; 0: up
  double longest_outage_s = 0.0;
  std::uint64_t board_resets = 0;
  std::uint64_t decoder_errors = 0;
  std::uint64_t watchdog_trips = 0;
  std::uint64_t firmware_frame_errors = 0;
  std::uint64_t driver_fault_samples = 0;
  std::uint64_t commands_sent = 0;
  std::uint64_t commands_incomplete = 0;
  double round_trip_p50_us = 0.0;
  double round_trip_p99_us = 0.0;
  double graph_p50_us = 0.0;
  double graph_p99_us = 0.0;
};

struct RestartRecord {
  std::string service;
  double at_s = 0.0;  // wall seconds since launch
  std::string why;    // how the previous instance ended
};

class RunSummary {
 public:
  explicit RunSummary(const config::Config& config);

  void on_wheel_state(core::Side side, std::int64_t stamp_ns, double velocity_rad_s);
  void on_odometry(std::uint64_t seq, const core::Pose2D& pose);
  void on_ground_truth(std::uint64_t seq, const core::Pose2D& pose);
  void set_timing(double sim_s, double wall_s) {
    sim_s_ = sim_s;
    wall_s_ = wall_s;
  }
  void set_memory(std::vector<ProcessMemory> memory) { memory_ = std::move(memory); }
  void set_restarts(std::vector<RestartRecord> restarts) { restarts_ = std::move(restarts); }
  void set_link(const LinkReport& link) { link_ = link; }
  const std::optional<LinkReport>& link() const { return link_; }
  void set_ready_after_s(double s) { ready_after_s_ = s; }
  void set_first_step_after_s(double s) { first_step_after_s_ = s; }

  const std::vector<SettleWindow>& windows() const { return windows_; }
  // The newest odometry pose with a ground-truth pose of the same tick.
  std::optional<std::pair<core::Pose2D, core::Pose2D>> final_poses() const;
  double p_fraction(core::Side side) const { return p_fraction_[side]; }
  // What in the summary is NaN or infinite (a means, a pose); empty if nothing.
  std::vector<std::string> non_finite() const;
  std::string format() const;
  // The same, for a program to read (ddsbot launch --summary-json; the
  // launcher adds the verdict): every number at full precision.
  nlohmann::json to_json() const;

 private:
  bool p_only_;
  double sample_period_s_;
  core::PerWheel<double> p_fraction_;
  core::PerWheel<std::optional<double>> last_stamp_s_;
  std::vector<SettleWindow> windows_;
  std::map<std::uint64_t, core::Pose2D> odometry_;
  std::map<std::uint64_t, core::Pose2D> truth_;
  double sim_s_ = 0.0;
  double wall_s_ = 0.0;
  std::optional<double> ready_after_s_;
  std::optional<double> first_step_after_s_;
  std::vector<ProcessMemory> memory_;
  std::vector<RestartRecord> restarts_;
  std::optional<LinkReport> link_;
};

}  // namespace ddsbot::launcher
