// Every parameter of ddsbot, declared once, one table per section.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_config/param.hpp"

namespace ddsbot::config {

const Table<Config>& graph_table();
const Table<core::RobotParams>& robot_table();
const Table<RobotHardware>& robot_hardware_table();
// The robot file: robot_table()'s keys and the hardware: block.
const Table<RobotFile>& robot_file_table();
const Table<core::MotorParams>& motor_table();
const Table<DdsSection>& dds_table();
const Table<PlantSection>& plant_table();
const Table<PlantFaults>& plant_faults_table();
const Table<core::NoiseParams>& noise_table();
const Table<core::ControllerSettings>& controller_table();
const Table<OdometrySection>& odometry_table();
const Table<ScenarioSection>& scenario_table();
const Table<core::Segment>& segment_table();
const Table<RunSection>& run_table();
const Table<ServiceSpec>& service_table();
const Table<GatewaySection>& gateway_table();
const Table<SimavrSection>& simavr_table();
const Table<BridgeSection>& bridge_table();
const Table<Ros2Section>& ros2_table();
// A robot.name's problem ("" if it has none): a ROS 2 name token.
std::string check_ros2_name(const std::string& text);
// ros2.namespace and ros2.frame_prefix with "{robot}" replaced by robot.name.
std::string with_robot_name(std::string text, const std::string& robot_name);
const Table<Fault>& fault_table();

// The reference of every key, as `ddsbot params` and docs/configuration.md show it.
struct ParamGroup {
  std::string title;
  std::string file;  // which file the keys are in
  std::vector<ParamDoc> params;
};
std::vector<ParamGroup> param_reference();

// The `robot:` key, declared with the graph's keys: a path to the robot
// constants file, relative to the file it is in, or the constants inline.
Param<Config> robot_param();
// The `services:` list: names unique, at least one entry.
Param<Config> services_param();

// A key whose value is given inline (a map, or a list), or as a path to a
// file holding it, relative to the file that names it (robot: robot.yaml).
void read_inline_or_file(const Value& value, const char* what, bool inline_is_map,
                         const std::function<void(const Value&)>& read);
// Hardware mode: "" if a telemetry frame fits on the wire at the robot's hardware.baud
// within robot.sample_period_s, else why not.
std::string check_link_budget(const Config& config);
// A service name: letters, digits, '_' and '-'; "" if fine, else why not.
std::string check_service_name(const std::string& name);

}  // namespace ddsbot::config
