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

struct DdsSection {
  int domain_id{};
};

struct PlantSection {
  PlantClock clock{};
  double lockstep_timeout_s{};  // waiting time without an answer before the plant gives up
  double command_timeout_s{};   // realtime: older commands are replaced by 0 V (message time)
  core::SimulationParams simulation;
};

struct OdometrySection {
  core::IntegrationMethod method{};
};

struct ScenarioSection {
  std::vector<core::Segment> segments;
};

struct RunSection {
  double duration_s{};         // simulated seconds; 0: until stopped
  double startup_timeout_s{};  // for every service of the graph to say READY
  std::string trace_dir;       // empty: no CSV traces
};

struct ServiceSpec {
  std::string name;
  std::string executable;
  std::vector<std::string> args;
  RestartPolicy restart{};
  int max_restarts{};
  double backoff_s{};
  std::optional<Mode> only_in_mode;
  bool clock{};  // its end is the run's end

  int line = 0;  // where the entry is in the file, for messages after loading
  int column = 0;
};

struct Config {
  std::string path;  // the file that was loaded
  Mode mode{};
  core::RobotParams robot;
  DdsSection dds;
  PlantSection plant;
  core::ControllerSettings controller;
  OdometrySection odometry;
  ScenarioSection scenario;
  RunSection run;
  std::vector<ServiceSpec> services;

  bool lockstep() const { return mode == Mode::simulated && plant.clock == PlantClock::lockstep; }
};

// A service without only_in_mode runs in every mode.
inline bool runs_in_mode(const ServiceSpec& spec, Mode mode) {
  return !spec.only_in_mode || *spec.only_in_mode == mode;
}

}  // namespace ddsbot::config
