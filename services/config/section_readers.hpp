// One reader per configuration section. Each takes the section's MapReader by
// value and calls finish() on it, so no section can forget to report unknown keys.
#pragma once

#include <vector>

#include "config/config.hpp"
#include "config/yaml_reader.hpp"

namespace ddsbot::config {

// The whole robot constants file (its top level, not a section of the main file).
void read_robot(MapReader map, RobotConfig& out);
void read_plant(MapReader map, PlantConfig& out);
void read_controller(MapReader map, ControllerConfig& out);
void read_odometry(MapReader map, OdometryConfig& out);
void read_run(MapReader map, RunConfig& out);
void read_dds(MapReader map, int& domain_id);

// list_readers.cpp: the sections that are lists of items.
void read_scenario(MapReader map, ScenarioConfig& out);
// `list` is the value of the top-level `services` key: a non-empty sequence.
void read_services(const Value& list, std::vector<ServiceSpec>& out);

}  // namespace ddsbot::config
