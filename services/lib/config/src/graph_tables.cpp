// The graph config's sections (config/sim.yaml). Every time and duration is
// bounded, far below what int64 nanoseconds hold (2.9e11 years).
#include <cctype>
#include <cstdint>

#include "ddsbot_config/param_builders.hpp"
#include "ddsbot_config/section_builders.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_core/address.hpp"

namespace ddsbot::config {

using core::ControllerSettings;
using core::NoiseParams;
using core::SimulationParams;

namespace {

std::string check_ipv4(const std::string& text) {
  if (core::is_ipv4(text)) return "";
  return "expected an IPv4 address such as 192.168.1.20 (got '" + text + "')";
}

std::string check_server(const std::string& text) {
  return text.empty() ? "" : core::parse_ipv4_port(text).problem;
}

// ROS 2's names (the "Topic and Service names" design article): tokens of
// letters, digits and underscores, not starting with a digit.
bool is_ros2_token(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  for (char c : token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// "{robot}" is checked as robot.name is: a token.
std::string with_robot_token(const std::string& text) { return with_robot_name(text, "robot"); }

// Tokens joined by `/`, none empty.
bool is_ros2_path(const std::string& text) {
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = text.find('/', start);
    if (!is_ros2_token(text.substr(start, slash - start))) return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

std::string check_ros2_namespace(const std::string& raw) {
  const std::string text = with_robot_token(raw);
  if (text == "/" || (text.size() > 1 && text[0] == '/' && is_ros2_path(text.substr(1)))) return "";
  return "expected / or an absolute ROS 2 namespace such as /robot_a (tokens of letters, digits "
         "and _, not starting with a digit; {robot} for robot.name), got '" + raw + "'";
}

std::string check_ros2_frame_prefix(const std::string& raw) {
  const std::string text = with_robot_token(raw);
  if (text.empty() || (text.back() == '/' && is_ros2_path(text.substr(0, text.size() - 1))))
    return "";
  return "expected empty or a prefix ending in / such as robot_a/ ({robot} for robot.name), got '" +
         raw + "'";
}

std::string check_ros2_frame(const std::string& text) {
  if (is_ros2_path(text)) return "";
  return "expected a frame id such as odom (letters, digits and _), got '" + text + "'";
}

}  // namespace

std::string with_robot_name(std::string text, const std::string& robot_name) {
  static const std::string placeholder = "{robot}";
  for (std::size_t at = text.find(placeholder); at != std::string::npos;
       at = text.find(placeholder, at + robot_name.size())) {
    text.replace(at, placeholder.size(), robot_name);
  }
  return text;
}

std::string check_ros2_name(const std::string& text) {
  if (is_ros2_token(text)) return "";
  return "expected a ROS 2 name token such as robot_a (letters, digits and _, not starting with "
         "a digit), got '" + text + "'";
}

const Table<DdsSecurity>& dds_security_table() {
  static const Table<DdsSecurity> table({
      text<&DdsSecurity::keys>(
          "keys", std::string(), TypeName{"path"},
          "DDS Security for every participant of the graph: the keystore `ddsbot keys init DIR` "
          "made (authenticated, access-controlled, encrypted), relative to the working folder; "
          "empty: off"),
  });
  return table;
}

const Table<DdsSection>& dds_table() {
  static const Table<DdsSection> table({
      integer<&DdsSection::domain_id>(
          "domain_id", 0, Unit{""}, 0, kMaxDomainId,
          "DDS domain; --domain, else DDSBOT_DOMAIN_ID in the environment, overrides it"),
      choice<&DdsSection::transport>(
          "transport", DdsTransport::udp,
          "udp: every sample over UDP, nothing in /dev/shm; automatic: Fast DDS's shared memory "
          "between the processes of one host, UDP to other hosts and for discovery; shm: shared "
          "memory only, discovery too, for a graph on one host (no dds.peers, no discovery "
          "server). Over shared memory a service killed mid-send can stall those it talks to "
          "for 1-2 s (Fast DDS 2.9.1); what a killed process leaves in /dev/shm goes at the "
          "run's end, or at the next launch"),
      text_list<&DdsSection::peers>(
          "peers",
          "a graph over several hosts: every host's IPv4 address, the same list on each; a "
          "host talks on the one that is its own; empty: one host, over loopback",
          &check_ipv4),
      text<&DdsSection::discovery_server>(
          "discovery_server", std::string(), TypeName{"IPv4:PORT"},
          "a Fast DDS discovery server (`fastdds discovery`) that introduces every participant, "
          "instead of unicast discovery among dds.peers; empty: none",
          &check_server),
      flag<&DdsSection::start_discovery_server>(
          "start_discovery_server", false,
          "the launcher of the host that owns discovery_server's address starts the server, "
          "and stops it after the run"),
      section<&DdsSection::security>("security", &dds_security_table),
  });
  return table;
}

const Table<NoiseParams>& noise_table() {
  static const Table<NoiseParams> table({
      flag<&NoiseParams::enabled>("enabled", false, "add measurement noise, as the course's Simulink model does"),
      number<&NoiseParams::power>(
          "power", 1e-4, Unit{"(rad/s)^2*s"}, Range::between(0.0, 1.0),
          "band-limited white noise power, as Simulink's block takes it; std dev sqrt(power/sample_time_s)"),
      number<&NoiseParams::sample_time_s>("sample_time_s", 0.01, Unit{"s"},
                                          Range::between(0.0001, 10.0),
                                          "the noise block's sample time"),
      integer<&NoiseParams::seed>("seed", 1, Unit{""}, 0, INT64_MAX,
                                  "random seed: the same seed gives the same run"),
  });
  return table;
}

const Table<PlantFaults>& plant_faults_table() {
  static const Table<PlantFaults> table({
      integer<&PlantFaults::lose_samples_every_ticks>(
          "lose_samples_every_ticks", 0, Unit{"ticks"}, 0, 1000000,
          "fault injection, lockstep: every Nth tick the plant acts as if the wire lost that "
          "tick's states and then each wheel's first answer, so that the re-send must repair "
          "both; 0: never"),
  });
  return table;
}

const Table<PlantSection>& plant_table() {
  static const Table<PlantSection> table({
      choice<&PlantSection::clock>(
          "clock", PlantClock::lockstep,
          "lockstep: step once every wheel answered, as fast as possible, deterministic; "
          "realtime: one tick per sample period of wall time"),
      number<&PlantSection::lockstep_timeout_s>(
          "lockstep_timeout_s", 5.0, Unit{"s"}, Range::above(0.0, 3600.0),
          "lockstep: how long a wheel may leave a tick unanswered before the run fails "
          "(the plant's own waiting time: a paused graph does not count)"),
      number<&PlantSection::command_timeout_s>(
          "command_timeout_s", 0.05, Unit{"s"}, Range::above(0.0, 60.0),
          "realtime: a command older than this (message time) is replaced by 0 V"),
      integer<&PlantSection::simulation, &SimulationParams::ground_truth_substeps>(
          "ground_truth_substeps", 20, Unit{""}, 1, 10000,
          "pose integration steps per tick for the true pose"),
      number<&PlantSection::simulation, &SimulationParams::command_delay_s>(
          "command_delay_s", 0.0, Unit{"s"}, Range::between(0.0, 0.1),
          "a command takes effect this long after its sample, as over the serial link "
          "(less than the sample period)"),
      number<&PlantSection::simulation, &SimulationParams::quadrature_phase_error>(
          "quadrature_phase_error", 0.0, Unit{"count"}, Range::between(-0.25, 0.25),
          "one encoder channel's edges lag the ideal grid by this much (the plant and the "
          "simulated Arduino)"),
      section<&PlantSection::simulation, &SimulationParams::noise>("noise", &noise_table),
      section<&PlantSection::faults>("faults", &plant_faults_table),
      optional_per_wheel<&PlantSection::simulation, &SimulationParams::true_motors>(
          "true_motors", &motor_table,
          "optional, both wheels: the simulated motors as they truly are, when they differ "
          "from robot.motors (the controllers' model); absent: robot.motors"),
  });
  return table;
}

// One axis of the body-twist limiter, in that axis's units.
Table<core::AxisLimits> axis_limits_table(const char* speed, const char* accel, const char* jerk,
                                          const char* forward, const char* backward) {
  using core::AxisLimits;
  const std::string fwd(forward), back(backward);
  return Table<AxisLimits>({
      number<&AxisLimits::max_speed>("max_speed", 0.0, Unit{speed}, Range::between(0.0, 1000.0),
                                     ("the fastest " + fwd + "; 0: no limit").c_str()),
      number<&AxisLimits::max_reverse_speed>("max_reverse_speed", 0.0, Unit{speed},
                                             Range::between(0.0, 1000.0),
                                             ("the fastest " + back + ", as a magnitude; 0: no limit").c_str()),
      number<&AxisLimits::max_acceleration>("max_acceleration", 0.0, Unit{accel},
                                            Range::between(0.0, 1e6),
                                            "speeding up at most this fast; 0: no limit"),
      number<&AxisLimits::max_deceleration>("max_deceleration", 0.0, Unit{accel},
                                            Range::between(0.0, 1e6),
                                            "slowing down at most this fast; 0: no limit"),
      number<&AxisLimits::max_jerk>("max_jerk", 0.0, Unit{jerk}, Range::between(0.0, 1e8),
                                    "the acceleration changing at most this fast (S-curves); "
                                    "0: no limit"),
  });
}

const Table<core::AxisLimits>& linear_limits_table() {
  static const Table<core::AxisLimits> table =
      axis_limits_table("m/s", "m/s^2", "m/s^3", "forward speed", "backward speed");
  return table;
}

const Table<core::AxisLimits>& angular_limits_table() {
  static const Table<core::AxisLimits> table = axis_limits_table(
      "rad/s", "rad/s^2", "rad/s^3", "counter-clockwise yaw rate", "clockwise yaw rate");
  return table;
}

const Table<core::TwistLimits>& twist_limits_table() {
  static const Table<core::TwistLimits> table({
      section<&core::TwistLimits::linear>("linear", &linear_limits_table),
      section<&core::TwistLimits::angular>("angular", &angular_limits_table),
  });
  return table;
}

const Table<ControllerSettings>& controller_table() {
  static const Table<ControllerSettings> table({
      number<&ControllerSettings::kp_v_s_per_rad>(
          "kp_v_s_per_rad", 2.0, Unit{"V*s/rad"}, Range::between(0.0, 1000.0),
          "proportional gain; K*Kp = 4.4 settles within 20 % of the setpoint (the course's spec)"),
      number<&ControllerSettings::ki_v_per_rad>("ki_v_per_rad", 0.0, Unit{"V/rad"},
                                                Range::between(0.0, 10000.0),
                                                "integral gain; 0: pure P, as in the course"),
      flag<&ControllerSettings::feedforward>("feedforward", false,
                                             "add u_ff = setpoint/K of the wheel's motor"),
      number<&ControllerSettings::setpoint_timeout_s>(
          "setpoint_timeout_s", 0.5, Unit{"s"}, Range::above(0.0, 60.0),
          "a setpoint older than this (message time) commands 0 V"),
      choice<&ControllerSettings::setpoint_source>(
          "setpoint_source", core::ReferenceSource::any,
          "which references to follow: wheel setpoints, body commands, or the newest of either"),
      choice<&ControllerSettings::velocity_estimator>(
          "velocity_estimator", core::VelocityEstimatorKind::automatic,
          "wheel speed: the difference quotient (as in the course), or edge timing (times of encoder "
          "edges); automatic: edge timing in hardware mode, the difference quotient in "
          "simulated mode"),
      section<&ControllerSettings::limits>("limits", &twist_limits_table),
  });
  return table;
}

const Table<OdometrySection>& odometry_table() {
  static const Table<OdometrySection> table({
      choice<&OdometrySection::method>(
          "method", core::IntegrationMethod::exact,
          "exact: constant-curvature arc per tick; euler: the course's forward-Euler update"),
      choice<&OdometrySection::input>(
          "input", OdometryInput::automatic,
          "where the wheels' counts come from. automatic: in lockstep the clock's tick "
          "digests (64 ticks a sample, so odometry is off each tick's critical path; its "
          "estimates come in bursts, every value the same), otherwise the wheel states; "
          "wheel-states: always the wheel states, one sample per wheel and tick"),
  });
  return table;
}

const Table<RunSection>& run_table() {
  static const Table<RunSection> table({
      number<&RunSection::duration_s>("duration_s", 14.0, Unit{"s"}, Range::between(0.0, 1e7),
                                      "simulated seconds to run (--duration); 0: until stopped"),
      number<&RunSection::startup_timeout_s>(
          "startup_timeout_s", 20.0, Unit{"s"}, Range::above(0.0, 3600.0),
          "how long every service may take to say READY before the run fails"),
      text<&RunSection::trace_dir>("trace_dir", std::string(), TypeName{"path"},
                                   "a folder for per-service CSV traces (--trace-dir); "
                                   "empty: none"),
      text<&RunSection::record>("record", std::string(), TypeName{"path"},
                                "every run records into DIR/<run id> (as --out would), "
                                "relative to the working folder; empty: only with --out"),
      number<&RunSection::record_budget_mib>(
          "record_budget_mib", 2048.0, Unit{"MiB"}, Range::above(0.0, 1e7),
          "the size run.record's folder may keep: past it, its oldest runs are removed at start"),
  });
  return table;
}

const Table<BridgeSection>& bridge_table() {
  static const Table<BridgeSection> table({
      text<&BridgeSection::address>(
          "address", std::string("127.0.0.1"), TypeName{"IPv4"},
          "where ddsbot-foxglove-bridge listens (WebSocket and the live page); 127.0.0.1: "
          "this machine only; 0.0.0.0: every interface, which needs tls_certificate, tls_key "
          "and token_file",
          &check_ipv4),
      integer<&BridgeSection::port>("port", 8765, Unit{""}, 1, 65535,
                                    "the bridge's TCP port: ws://ADDRESS:PORT, and the page at "
                                    "http://ADDRESS:PORT/"),
      flag<&BridgeSection::allow_drive>(
          "allow_drive", false,
          "clients may publish the body command (ddsbot/body/command): Foxglove's teleop "
          "panel, the page's keys; off: the bridge only shows"),
      integer<&BridgeSection::client_queue_messages>(
          "client_queue_messages", 2048, Unit{"messages"}, 16, 1000000,
          "messages held for a client that reads slowly; past it its oldest are dropped and "
          "counted, so that it never holds the graph back"),
      number<&BridgeSection::max_rate_hz>(
          "max_rate_hz", 200.0, Unit{"Hz"}, Range::between(0.0, 1e6),
          "the most messages a second each channel sends the clients (wall clock, in bursts "
          "of a tenth of a second's worth); the rest are skipped and counted. A lockstep run "
          "goes a hundred times faster than a live view can show: there each writer sends "
          "the bridge no more than this (ddsbot/live/batch); 0: every sample"),
      text<&BridgeSection::tls_certificate>(
          "tls_certificate", std::string(), TypeName{"path"},
          "the bridge's TLS certificate (PEM, its chain after it), relative to the working "
          "folder: wss:// and https:// instead of ws:// and http://; needed off 127.0.0.1"),
      text<&BridgeSection::tls_key>("tls_key", std::string(), TypeName{"path"},
                                    "the private key of tls_certificate (PEM, not encrypted)"),
      text<&BridgeSection::token_file>(
          "token_file", std::string(), TypeName{"path"},
          "a file whose first line (16 characters or more) every client must give, as "
          "?token=... or 'Authorization: Bearer ...'; needed off 127.0.0.1"),
  });
  return table;
}

const Table<Ros2Section>& ros2_table() {
  static const Table<Ros2Section> table({
      integer<&Ros2Section::domain_id>(
          "domain_id", 0, Unit{""}, 0, kMaxDomainId,
          "the ROS 2 domain ddsbot-ros2 joins; ROS_DOMAIN_ID in the environment overrides it"),
      text<&Ros2Section::ros_namespace>(
          "namespace", std::string("/{robot}"), TypeName{"ROS 2 namespace"},
          "the namespace of the robot's ROS 2 topics (/{robot}/odom, ...); {robot} is "
          "robot.name; /: none",
          &check_ros2_namespace),
      text<&Ros2Section::frame_prefix>(
          "frame_prefix", std::string("{robot}/"), TypeName{"text"},
          "put before every frame id ({robot}/odom, {robot}/base_link, ...); {robot} is "
          "robot.name; empty: none",
          &check_ros2_frame_prefix),
      text<&Ros2Section::odom_frame>("odom_frame", std::string("odom"), TypeName{"frame id"},
                                     "the frame odometry's pose is in (REP 105)",
                                     &check_ros2_frame),
      text<&Ros2Section::base_frame>("base_frame", std::string("base_link"),
                                     TypeName{"frame id"},
                                     "the robot's frame: on the ground, midway between the wheels",
                                     &check_ros2_frame),
      flag<&Ros2Section::cmd_vel_stamped>(
          "cmd_vel_stamped", true,
          "cmd_vel is geometry_msgs/TwistStamped (diff_drive_controller's default); false: "
          "geometry_msgs/Twist (teleop_twist_keyboard's default)"),
      flag<&Ros2Section::publish_tf>("publish_tf", true,
                                     "odom -> base_link on tf; off when another node (an EKF) "
                                     "publishes it"),
      choice<&Ros2Section::discovery>(
          "discovery", Ros2Discovery::subnet,
          "subnet: multicast discovery, as ROS 2's default; localhost: this machine only, as "
          "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST"),
      number<&Ros2Section::diagnostics_period_s>(
          "diagnostics_period_s", 1.0, Unit{"s"}, Range::above(0.0, 3600.0),
          "run time between two diagnostics messages"),
  });
  return table;
}

const Table<Config>& graph_table() {
  static const Table<Config> table({
      choice<&Config::mode>("mode", Mode::simulated,
                            "simulated: the plant stands in for the robot; hardware: the serial "
                            "gateway drives it (--mode)"),
      robot_param(),
      section<&Config::dds>("dds", &dds_table),
      section<&Config::plant>("plant", &plant_table),
      section<&Config::controller>("controller", &controller_table),
      section<&Config::odometry>("odometry", &odometry_table),
      section<&Config::scenario>("scenario", &scenario_table),
      section<&Config::run>("run", &run_table),
      section<&Config::gateway>("gateway", &gateway_table),
      section<&Config::simavr>("simavr", &simavr_table),
      section<&Config::bridge>("bridge", &bridge_table),
      section<&Config::ros2>("ros2", &ros2_table),
      services_param(),
  });
  return table;
}

}  // namespace ddsbot::config
