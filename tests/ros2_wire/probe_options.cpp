#include "probe_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace ros2_probe {
namespace {

bool parse_real(const std::string& text, double& value) {
  if (text.empty()) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

bool parse_u32(const std::string& text, std::uint32_t& value) {
  if (text.empty() || text[0] == '-' || text[0] == '+') {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || parsed > UINT32_MAX) {
    return false;
  }
  value = static_cast<std::uint32_t>(parsed);
  return true;
}

bool parse_cmd_vel(const std::string& text, CmdVel& cmd_vel) {
  const auto comma = text.find(',');
  return comma != std::string::npos && parse_real(text.substr(0, comma), cmd_vel.linear_m_per_s) &&
         parse_real(text.substr(comma + 1), cmd_vel.angular_rad_per_s);
}

// "/robot_a/" -> "/robot_a"; "/" stays "/". Empty or relative is refused.
bool normalise_namespace(std::string text, std::string& ros_namespace) {
  if (text.empty() || text[0] != '/') {
    return false;
  }
  while (text.size() > 1 && text.back() == '/') {
    text.pop_back();
  }
  ros_namespace = text;
  return true;
}

// Applies one "--name value"; returns an error text, empty on success.
std::string apply_valued(const std::string& name, const std::string& value, ProbeOptions& options) {
  double real = 0.0;
  if (name == "--domain") {
    return parse_u32(value, options.domain_id) && options.domain_id <= 232 ? "" : "bad --domain";
  }
  if (name == "--namespace") {
    return normalise_namespace(value, options.ros_namespace) ? "" : "--namespace must start with /";
  }
  if (name == "--out") {
    options.out_dir = value;
    return value.empty() ? "empty --out" : "";
  }
  if (name == "--cmd-vel") {
    CmdVel cmd_vel;
    if (!parse_cmd_vel(value, cmd_vel)) {
      return "--cmd-vel wants LINEAR,ANGULAR";
    }
    options.cmd_vel = cmd_vel;
    return "";
  }
  if (name == "--cmd-vel-type") {
    if (value == "stamped" || value == "twist") {
      options.cmd_vel_type = value == "stamped" ? CmdVelType::stamped : CmdVelType::twist;
      return "";
    }
    return "--cmd-vel-type is stamped or twist";
  }
  if (name == "--cmd-vel-rate-hz") {
    if (!parse_real(value, real) || real <= 0.0 || real > 1000.0) {
      return "--cmd-vel-rate-hz must be in (0, 1000]";
    }
    options.cmd_vel_rate_hz = real;
    return "";
  }
  if (name == "--raw-count") {
    return parse_u32(value, options.raw_count) ? "" : "bad --raw-count";
  }
  if (name == "--duration-s") {
    if (!parse_real(value, real) || real < 0.0) {
      return "bad --duration-s";
    }
    options.duration_s = real;
    return "";
  }
  if (name == "--crash-after-s") {
    if (!parse_real(value, real) || real <= 0.0) {
      return "bad --crash-after-s";
    }
    options.crash_after_s = real;
    return "";
  }
  if (name == "--ready-file") {
    options.ready_file = value;
    return value.empty() ? "empty --ready-file" : "";
  }
  return "unknown option " + name;
}

}  // namespace

ParseResult parse_options(int argc, char** argv) {
  ParseResult result;
  bool have_domain = false;
  bool have_namespace = false;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string name = args[i];
    if (name == "--help" || name == "-h") {
      result.outcome = ParseOutcome::help;
      return result;
    }
    if (name == "--localhost") {
      result.options.localhost_only = true;
      continue;
    }
    std::string value;
    const auto equals = name.find('=');
    if (name.rfind("--", 0) == 0 && equals != std::string::npos) {
      value = name.substr(equals + 1);
      name.resize(equals);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      result.error = "missing value for " + name;
      return result;
    }
    result.error = apply_valued(name, value, result.options);
    if (!result.error.empty()) {
      return result;
    }
    have_domain = have_domain || name == "--domain";
    have_namespace = have_namespace || name == "--namespace";
  }
  if (!have_domain || !have_namespace || result.options.out_dir.empty()) {
    result.error = "--domain, --namespace and --out are required";
    return result;
  }
  result.outcome = ParseOutcome::run;
  return result;
}

std::string usage_text() {
  return "usage: ddsbot-ros2-probe --domain N --namespace /NS --out DIR\n"
         "    [--localhost]                  discovery on 127.0.0.1 only (as "
         "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST)\n"
         "    [--cmd-vel LINEAR,ANGULAR]     publish this twist on rt/<ns>/cmd_vel (m/s, rad/s)\n"
         "    [--cmd-vel-type stamped|twist] geometry_msgs TwistStamped (default) or Twist\n"
         "    [--cmd-vel-rate-hz 20]\n"
         "    [--raw-count 50]               raw samples kept per captured topic\n"
         "    [--duration-s 0]               0: until SIGINT or SIGTERM\n"
         "    [--crash-after-s S]            die by SIGKILL S s after cmd_vel matched a reader:\n"
         "                                   a publisher that crashes, with no last zero twist\n"
         "    [--ready-file PATH]            created once all DDS entities exist\n";
}

std::string ros_topic(const std::string& ros_namespace, const std::string& name) {
  return ros_namespace == "/" ? "rt/" + name : "rt" + ros_namespace + "/" + name;
}

}  // namespace ros2_probe
