// The validated configuration of a whole ddsbot graph. The sections hold the
// core's own types (core::RobotParams, core::ControllerSettings,
// std::vector<core::Segment>, ...) with no mirror structs and no defaults
// written here: every key, default, unit and range is declared once, in
// tables.cpp, and load_config() fills these from it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/robot.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"

namespace ddsbot::config {

enum class Mode { simulated, hardware };
enum class PlantClock { lockstep, realtime };
enum class RestartPolicy { never, on_failure };
// Where odometry reads the wheels' counts. Automatic: from the clock's tick
// digests in lockstep, where nobody waits for odometry during a tick, and from
// the wheel states otherwise.
enum class OdometryInput { automatic, wheel_states };

// The largest DDS domain id the RTPS port mapping allows with default ports:
// dds.domain_id, --domain and DDSBOT_DOMAIN_ID are all checked against it.
inline constexpr int kMaxDomainId = 232;

// DDS Security for every participant of the graph (docs/security.md).
struct DdsSecurity {
  std::string keys;  // the keystore of `ddsbot keys init`; "": security off
};

// How a graph's participants talk: UDP only, shared memory between the
// processes of one host with UDP to the others and for discovery, or shared
// memory alone on one host (dds.transport).
enum class DdsTransport { udp, automatic, shm };

struct DdsSection {
  int domain_id{};
  DdsTransport transport{};
  std::vector<std::string> peers;  // IPv4: every host of the graph; empty: one host, loopback
  std::string discovery_server;    // "IPv4:PORT" of a Fast DDS discovery server; "": none
  bool start_discovery_server{};   // the launcher on the server's host starts it
  DdsSecurity security;
};

// Faults the plant stages on purpose, to show that the graph rides them out.
struct PlantFaults {
  int lose_samples_every_ticks{};  // lockstep: lose a tick's samples now and then; 0: never
};

struct PlantSection {
  PlantClock clock{};
  double lockstep_timeout_s{};  // waiting time without an answer before the plant gives up
  double command_timeout_s{};   // realtime: older commands are replaced by 0 V (message time)
  core::SimulationParams simulation;
  PlantFaults faults;
};

struct OdometrySection {
  core::IntegrationMethod method{};
  OdometryInput input{};
};

struct ScenarioSection {
  std::vector<core::Segment> segments;
};

struct RunSection {
  double duration_s{};         // simulated seconds; 0: until stopped
  double startup_timeout_s{};  // for every service of the graph to say READY
  std::string trace_dir;       // empty: no CSV traces
  std::string record;          // a folder every run records into (DIR/<run id>); empty: none
  double record_budget_mib{};  // the folder's size above which the oldest runs are removed
};

// How this robot is connected: facts of the robot, declared in its robot
// file beside its constants (hardware:), so that every config that names the
// robot file drives it with the same port, rate and wheel directions.
struct RobotHardware {
  std::string port;  // the Uno's serial port
  int baud{};
  bool invert_left_encoder{};  // a wheel mounted mirrored counts and turns the other way
  bool invert_right_encoder{};
  bool invert_left_motor{};
  bool invert_right_motor{};
};

// The robot file (config/robot.yaml): the constants, how it is connected,
// and its name among other robots.
struct RobotFile {
  core::RobotParams constants;
  std::optional<RobotHardware> hardware;  // absent: a robot that is only simulated
  std::string name;  // a ROS 2 name token: its ROS 2 namespace and frames
};

// The serial gateway to the Arduino (hardware mode): how it runs the link.
struct GatewaySection {
  double command_timeout_s{};    // after a sample, wait this long for both wheels' commands
  double firmware_watchdog_s{};  // the firmware zeroes the motors without a command this long
  double hello_timeout_s{};      // after opening the port, wait this long for the firmware
  double link_timeout_s{};       // without telemetry this long, the link is down
  double reconnect_min_s{};      // the backoff between attempts, doubling up to the max
  double reconnect_max_s{};
  double max_outage_s{};  // the link down this long (wall time) fails the run
};

enum class FaultKind { unplug, reset, garbage, drop, driver };

// A fault the simulated Arduino stages at a firmware time.
struct Fault {
  FaultKind kind{};
  double at_s{};        // firmware time since boot
  double duration_s{};  // unplug: how long; drop: for how long bytes are lost
  int bytes{};          // garbage: how many random bytes
};

// The simulated Arduino: the firmware binary on a simulated ATmega328P.
struct SimavrSection {
  std::string firmware;   // the ELF; empty: firmware/ddsbot_uno.elf of this build
  double motor_step_s{};  // the motors and encoders are stepped this often
  bool mirrored_right{};  // the right wheel is mounted mirrored, as on the robot
  std::vector<Fault> faults;
};

// The Foxglove bridge (ddsbot-foxglove-bridge, `ddsbot launch --live`).
struct BridgeSection {
  std::string address;          // IPv4 to bind
  int port{};
  bool allow_drive{};           // clients may publish the body command
  int client_queue_messages{};  // per client, before the oldest are dropped
  double max_rate_hz{};         // per channel, to the clients; 0: every sample
  std::string tls_certificate;  // PEM; with tls_key: wss:// and https://
  std::string tls_key;          // PEM
  std::string token_file;       // its first line: the token every client must give
};

// How ddsbot-ros2 finds ROS 2 tools: as ROS_AUTOMATIC_DISCOVERY_RANGE does.
enum class Ros2Discovery { subnet, localhost };

// ddsbot-ros2 (`ddsbot launch --ros2`): the robot on ROS 2's topics.
// "{robot}" in a name stands for robot.name.
struct Ros2Section {
  int domain_id{};               // ROS_DOMAIN_ID in the environment overrides it
  std::string ros_namespace;     // e.g. /{robot}; "/": none
  std::string frame_prefix;      // e.g. {robot}/; "": none
  std::string odom_frame;        // the pose's frame, before the prefix
  std::string base_frame;        // the robot's frame, before the prefix
  bool cmd_vel_stamped{};        // cmd_vel is geometry_msgs/TwistStamped, else Twist
  bool publish_tf{};             // odom -> base_link on tf
  Ros2Discovery discovery{};
  double diagnostics_period_s{};  // message time between two diagnostics
};

struct ServiceSpec {
  std::string name;
  std::string executable;
  std::vector<std::string> args;
  RestartPolicy restart{};
  int max_restarts{};
  double backoff_s{};
  std::optional<Mode> only_in_mode;
  bool clock{};         // its end is the run's end
  bool control_path{};  // launch --rt: SCHED_FIFO (the clock too, one above)
  std::string host;     // the machine it runs on, when a graph spans several (launch --host)

  std::string file;  // where the entry is, for messages after loading
  int line = 0;
  int column = 0;
};

// Where a key was in its file, for messages after loading.
struct SourcePlace {
  std::string file;
  int line = 0;
  int column = 0;
};

struct Config {
  std::string path;  // the file that was loaded
  Mode mode{};
  core::RobotParams robot;
  std::optional<RobotHardware> hardware;  // from the robot file; required in hardware mode
  std::string robot_name;                 // from the robot file
  SourcePlace robot_place;                // the robot file's map (or the inline one)
  SourcePlace baud_place;                 // its hardware.baud, or where it would be
  DdsSection dds;
  PlantSection plant;
  core::ControllerSettings controller;
  OdometrySection odometry;
  ScenarioSection scenario;
  RunSection run;
  GatewaySection gateway;
  SimavrSection simavr;
  BridgeSection bridge;
  Ros2Section ros2;
  std::vector<ServiceSpec> services;

  bool lockstep() const { return mode == Mode::simulated && plant.clock == PlantClock::lockstep; }
};

// A service without only_in_mode runs in every mode.
inline bool runs_in_mode(const ServiceSpec& spec, Mode mode) {
  return !spec.only_in_mode || *spec.only_in_mode == mode;
}

}  // namespace ddsbot::config
