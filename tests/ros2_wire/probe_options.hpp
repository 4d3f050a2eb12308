// Command line of ddsbot-ros2-probe, parsed by hand: the values are few, and
// a negative twist such as "--cmd-vel -0.2,0.5" must not be taken for an
// option, which generic parsers tend to do.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ros2_probe {

enum class CmdVelType { stamped, twist };

struct CmdVel {
  double linear_m_per_s = 0.0;
  double angular_rad_per_s = 0.0;
};

struct ProbeOptions {
  std::uint32_t domain_id = 0;
  std::string ros_namespace;  // "/" or "/a/b", no trailing slash
  std::string out_dir;
  bool localhost_only = false;
  std::optional<CmdVel> cmd_vel;
  CmdVelType cmd_vel_type = CmdVelType::stamped;
  double cmd_vel_rate_hz = 20.0;
  std::uint32_t raw_count = 50;
  double duration_s = 0.0;     // 0: until SIGINT or SIGTERM
  double crash_after_s = 0.0;  // > 0: SIGKILL itself then (a crashed publisher)
  std::string ready_file;      // empty: none
};

enum class ParseOutcome { run, help, bad_arguments };

struct ParseResult {
  ParseOutcome outcome = ParseOutcome::bad_arguments;
  ProbeOptions options;
  std::string error;  // set when outcome is bad_arguments
};

ParseResult parse_options(int argc, char** argv);
std::string usage_text();

// DDS topic name of a ROS 2 topic under the namespace: ("/robot_a", "odom")
// gives "rt/robot_a/odom", ("/", "odom") gives "rt/odom".
std::string ros_topic(const std::string& ros_namespace, const std::string& name);

}  // namespace ros2_probe
