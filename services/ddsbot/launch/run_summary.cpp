#include "launch/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_core/velocity_controller.hpp"

namespace ddsbot::launcher {

using core::Side;

namespace {
constexpr std::size_t kPosesKept = 512;

void keep_recent(std::map<std::uint64_t, core::Pose2D>& poses, std::uint64_t seq,
                 const core::Pose2D& pose) {
  poses[seq] = pose;
  while (poses.size() > kPosesKept) poses.erase(poses.begin());
}

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return std::string(buffer) + "\n";
}
}  // namespace

double SettleWindow::mean_rad_s(Side side) const {
  return samples[side] == 0 || covered_s[side] <= 0.0 ? std::nan("")
                                                      : sum_rad[side] / covered_s[side];
}

RunSummary::RunSummary(const config::Config& config)
    : p_only_(config.controller.ki_v_per_rad == 0.0 && !config.controller.feedforward),
      sample_period_s_(config.robot.sample_period_s) {
  for (Side side : core::kSides) {
    p_fraction_[side] =
        core::p_steady_state_fraction(config.controller.kp_v_s_per_rad, config.robot.motors[side]);
  }
  const core::Schedule schedule(config.scenario.segments);
  const core::DiffDriveKinematics kinematics(config.robot);
  double start_s = 0.0;
  for (std::size_t i = 0; i < config.scenario.segments.size(); ++i) {
    const core::Segment& segment = config.scenario.segments[i];
    SettleWindow window;
    window.segment_number = static_cast<int>(i) + 1;
    window.kind = config::to_string(segment.kind);
    window.segment_start_s = start_s;
    window.end_s = start_s + segment.duration_s;
    window.start_s = window.end_s - std::min(1.0, 0.5 * segment.duration_s);
    const core::ScheduledReference ref = schedule.at(0.5 * (window.start_s + window.end_s));
    for (Side side : core::kSides) {
      window.setpoint_rad_s[side] =
          ref.is_body ? kinematics.wheel_speed_rad_s(side, ref.twist) : ref.wheel_rad_s;
    }
    start_s = window.end_s;
    // A square wave or a ramp never settles; a window at rest says nothing.
    const bool settles =
        segment.kind != core::SegmentKind::square && segment.kind != core::SegmentKind::ramp;
    const bool moving =
        window.setpoint_rad_s[Side::left] != 0.0 || window.setpoint_rad_s[Side::right] != 0.0;
    if (settles && moving) windows_.push_back(window);
  }
}

void RunSummary::on_wheel_state(Side side, std::int64_t stamp_ns, double velocity_rad_s) {
  const double t_s = core::to_s(stamp_ns);
  // The velocity stamped t covers (previous stamp, t]: half-open on the other side.
  const double since_s = last_stamp_s_[side].value_or(t_s - sample_period_s_);
  last_stamp_s_[side] = t_s;
  for (SettleWindow& window : windows_) {
    if (t_s > window.start_s + 1e-9 && t_s <= window.end_s + 1e-9) {
      const double covers_s = t_s - std::max(since_s, window.start_s);
      window.sum_rad[side] += velocity_rad_s * covers_s;
      window.covered_s[side] += covers_s;
      ++window.samples[side];
    }
  }
}

void RunSummary::on_odometry(std::uint64_t seq, const core::Pose2D& pose) {
  keep_recent(odometry_, seq, pose);
}

void RunSummary::on_ground_truth(std::uint64_t seq, const core::Pose2D& pose) {
  keep_recent(truth_, seq, pose);
}

std::optional<std::pair<core::Pose2D, core::Pose2D>> RunSummary::final_poses() const {
  for (auto it = odometry_.rbegin(); it != odometry_.rend(); ++it) {
    auto truth = truth_.find(it->first);
    if (truth != truth_.end()) return std::make_pair(it->second, truth->second);
  }
  return std::nullopt;
}

std::vector<std::string> RunSummary::non_finite() const {
  std::vector<std::string> found;
  for (const SettleWindow& w : windows_) {
    for (Side side : core::kSides) {
      if (w.samples[side] > 0 && !std::isfinite(w.mean_rad_s(side))) {
        found.push_back("segment " + std::to_string(w.segment_number) + " " + core::name(side) +
                        " mean speed");
      }
    }
  }
  if (auto poses = final_poses()) {
    const auto finite = [](const core::Pose2D& p) {
      return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.phi_rad);
    };
    if (!finite(poses->first)) found.push_back("odometry pose");
    if (!finite(poses->second)) found.push_back("ground-truth pose");
  }
  return found;
}

std::string RunSummary::format() const {
  std::string out = "\n== ddsbot run summary ==\n";
  out += line("%-14s %-13s %-6s %10s %12s %12s", "segment", "window [s]", "wheel", "setpoint",
              "measured", p_only_ ? "P theory" : "P theory*");
  out += line("%-14s %-13s %-6s %10s %12s %12s", "", "", "", "[rad/s]", "mean [rad/s]", "[rad/s]");
  for (const SettleWindow& w : windows_) {
    if (w.samples[Side::left] == 0 && w.samples[Side::right] == 0) continue;  // not reached
    for (Side side : core::kSides) {
      char label[32];
      char span[32];
      std::snprintf(label, sizeof label, "%d %s", w.segment_number, w.kind.c_str());
      std::snprintf(span, sizeof span, "%.2f-%.2f", w.start_s, w.end_s);
      out += line("%-14s %-13s %-6s %10.3f %12.3f %12.3f", side == Side::left ? label : "",
                  side == Side::left ? span : "", core::name(side), w.setpoint_rad_s[side],
                  w.mean_rad_s(side), p_fraction_[side] * w.setpoint_rad_s[side]);
    }
  }
  out +=
      line("P theory: K*Kp/(1+K*Kp)*setpoint = %.4f*setpoint (left), %.4f (right)%s",
           p_fraction_[Side::left], p_fraction_[Side::right],
           p_only_ ? "" : "; * the controller has integral or feedforward, so it does not apply");

  if (auto poses = final_poses()) {
    const core::Pose2D& odo = poses->first;
    const core::Pose2D& truth = poses->second;
    out += "\n";
    out += line("%-13s %10s %10s %12s", "pose", "x [m]", "y [m]", "phi [rad]");
    out += line("%-13s %10.4f %10.4f %12.5f", "odometry", odo.x_m, odo.y_m, odo.phi_rad);
    out += line("%-13s %10.4f %10.4f %12.5f", "ground truth", truth.x_m, truth.y_m, truth.phi_rad);
    out += line("position error %.2f mm, heading error %.3f mrad",
                1e3 * std::hypot(odo.x_m - truth.x_m, odo.y_m - truth.y_m),
                1e3 * (odo.phi_rad - truth.phi_rad));
  } else {
    out += "\nno odometry and ground truth of the same tick were received\n";
  }

  out += "\n";
  out += line("sim time %.2f s, wall time %.2f s, sim/wall %.2f", sim_s_, wall_s_,
              wall_s_ > 0.0 ? sim_s_ / wall_s_ : 0.0);
  if (ready_after_s_) {
    out += line("all services ready %.0f ms after launch", 1e3 * *ready_after_s_);
  }
  if (first_step_after_s_) {
    out +=
        line("graph matched (first tick stepped) %.0f ms after launch", 1e3 * *first_step_after_s_);
  }
  if (!memory_.empty()) {
    // Flat memory shows as the same RSS at a tenth of the run and at its end.
    out += line("%-18s %14s %14s %12s", "memory", "RSS [MiB] 10%", "RSS [MiB] end", "peak [MiB]");
    for (const ProcessMemory& m : memory_) {
      const auto mib = [](long kib) { return static_cast<double>(kib) / 1024.0; };
      out += line("%-18s %14.1f %14.1f %12.1f", m.service.c_str(), mib(m.early_rss_kib),
                  mib(m.rss_kib), mib(m.peak_rss_kib));
    }
  }
  if (link_) {
    const LinkReport& l = *link_;
    out += line("serial link %s: %s", l.port.c_str(), l.state.c_str());
    out += line("  frames %llu received, %llu lost; %llu CRC, %llu framing, %llu version errors",
                static_cast<unsigned long long>(l.frames_received),
                static_cast<unsigned long long>(l.frames_lost),
                static_cast<unsigned long long>(l.crc_errors),
                static_cast<unsigned long long>(l.framing_errors),
                static_cast<unsigned long long>(l.version_errors));
    out += line("  %llu reconnects, %llu board resets; commands %llu sent, %llu incomplete",
                static_cast<unsigned long long>(l.reconnects),
                static_cast<unsigned long long>(l.board_resets),
                static_cast<unsigned long long>(l.commands_sent),
                static_cast<unsigned long long>(l.commands_incomplete));
    out += line(
        "  firmware: %llu decoder errors, %llu watchdog trips, %llu bad frames received, "
        "%llu deadlines missed; %llu samples with a driver fault",
        static_cast<unsigned long long>(l.decoder_errors),
        static_cast<unsigned long long>(l.watchdog_trips),
        static_cast<unsigned long long>(l.firmware_frame_errors),
        static_cast<unsigned long long>(l.deadlines_missed),
        static_cast<unsigned long long>(l.driver_fault_samples));
    out += line(
        "  sample -> command at the firmware: median %.0f us, p99 %.0f us (the graph: "
        "median %.0f us, p99 %.0f us)",
        l.round_trip_p50_us, l.round_trip_p99_us, l.graph_p50_us, l.graph_p99_us);
    if (l.outage_s > 0.0) {
      out += line("  longest outage %.2f s; DOWN at the end, for %.2f s", l.longest_outage_s,
                  l.outage_s);
    } else {
      out += line("  longest outage %.2f s", l.longest_outage_s);
    }
  }
  if (!restarts_.empty()) {
    out += line("%-18s %10s  %s", "restarts", "at [s]", "after the previous instance");
    for (const RestartRecord& r : restarts_) {
      out += line("%-18s %10.2f  %s", r.service.c_str(), r.at_s, r.why.c_str());
    }
  }
  for (const std::string& what : non_finite()) {
    out += line("NOT FINITE: %s (NaN or infinite)", what.c_str());
  }
  return out;
}

nlohmann::json RunSummary::to_json() const {
  using nlohmann::json;
  // NaN has no JSON spelling: a value that is not finite is null.
  const auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json out;
  out["schema"] = "ddsbot.run_summary/1";
  json segments = json::array();
  for (const SettleWindow& w : windows_) {
    if (w.samples[Side::left] == 0 && w.samples[Side::right] == 0) continue;  // not reached
    json wheels;
    for (Side side : core::kSides) {
      wheels[core::name(side)] = {
          {"setpoint_rad_s", number(w.setpoint_rad_s[side])},
          {"mean_rad_s", number(w.mean_rad_s(side))},
          {"p_theory_rad_s", number(p_fraction_[side] * w.setpoint_rad_s[side])},
          {"samples", w.samples[side]}};
    }
    segments.push_back({{"number", w.segment_number},
                        {"kind", w.kind},
                        {"window_s", {w.start_s, w.end_s}},
                        {"wheels", wheels}});
  }
  out["segments"] = segments;
  out["p_only"] = p_only_;
  if (auto poses = final_poses()) {
    const auto pose = [&](const core::Pose2D& p) {
      return json{{"x_m", number(p.x_m)}, {"y_m", number(p.y_m)}, {"phi_rad", number(p.phi_rad)}};
    };
    const core::Pose2D& odo = poses->first;
    const core::Pose2D& truth = poses->second;
    out["pose"] = {{"odometry", pose(odo)},
                   {"ground_truth", pose(truth)},
                   {"position_error_m", number(std::hypot(odo.x_m - truth.x_m, odo.y_m - truth.y_m))},
                   {"heading_error_rad", number(odo.phi_rad - truth.phi_rad)}};
  } else {
    out["pose"] = nullptr;
  }
  out["sim_s"] = sim_s_;
  out["wall_s"] = wall_s_;
  out["sim_per_wall"] = wall_s_ > 0.0 ? sim_s_ / wall_s_ : 0.0;
  out["ready_after_s"] = ready_after_s_ ? json(*ready_after_s_) : json(nullptr);
  out["first_step_after_s"] = first_step_after_s_ ? json(*first_step_after_s_) : json(nullptr);
  json memory = json::array();
  for (const ProcessMemory& m : memory_) {
    memory.push_back({{"service", m.service},
                      {"rss_kib", m.rss_kib},
                      {"early_rss_kib", m.early_rss_kib},
                      {"peak_rss_kib", m.peak_rss_kib}});
  }
  out["memory"] = memory;
  json restarts = json::array();
  for (const RestartRecord& r : restarts_) {
    restarts.push_back({{"service", r.service}, {"at_s", r.at_s}, {"why", r.why}});
  }
  out["restarts"] = restarts;
  if (link_) {
    const LinkReport& l = *link_;
    out["link"] = {{"port", l.port},
                   {"linked", l.linked},
                   {"state", l.state},
                   {"frames_received", l.frames_received},
                   {"frames_lost", l.frames_lost},
                   {"deadlines_missed", l.deadlines_missed},
                   {"crc_errors", l.crc_errors},
                   {"framing_errors", l.framing_errors},
                   {"version_errors", l.version_errors},
                   {"reconnects", l.reconnects},
                   {"outage_s", l.outage_s},
                   {"longest_outage_s", l.longest_outage_s},
                   {"board_resets", l.board_resets},
                   {"decoder_errors", l.decoder_errors},
                   {"watchdog_trips", l.watchdog_trips},
                   {"firmware_frame_errors", l.firmware_frame_errors},
                   {"driver_fault_samples", l.driver_fault_samples},
                   {"commands_sent", l.commands_sent},
                   {"commands_incomplete", l.commands_incomplete},
                   {"round_trip_p50_us", l.round_trip_p50_us},
                   {"round_trip_p99_us", l.round_trip_p99_us},
                   {"graph_p50_us", l.graph_p50_us},
                   {"graph_p99_us", l.graph_p99_us}};
  } else {
    out["link"] = nullptr;
  }
  out["non_finite"] = non_finite();
  return out;
}

}  // namespace ddsbot::launcher
