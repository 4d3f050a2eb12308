#include "commands/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>

#include "commands/recording_input.hpp"
#include "ddsbot_identification/identify.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::launcher {

namespace {

double positive(const YAML::Node& motor, const char* key, const std::string& where) {
  const YAML::Node value = motor[key];
  if (!value) throw std::runtime_error(where + ": no " + key);
  double number = 0.0;
  try {
    number = value.as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where + "." + key + ": not a number");
  }
  if (!(number > 0.0)) throw std::runtime_error(where + "." + key + ": must be > 0");
  return number;
}

core::PerWheel<core::MotorParams> motors_of(const YAML::Node& motors, const std::string& path) {
  core::PerWheel<core::MotorParams> out;
  for (core::Side side : core::kSides) {
    const std::string where = path + ": motors." + core::name(side);
    const YAML::Node motor = motors[core::name(side)];
    if (!motor || !motor.IsMap()) throw std::runtime_error(where + ": missing");
    out[side] = {positive(motor, "gain_rad_per_v_s", where), positive(motor, "sigma_per_s", where)};
  }
  return out;
}

}  // namespace

core::PerWheel<core::MotorParams> read_motors(const std::string& path) {
  // A recording of an open-loop step: identified here, as `ddsbot sysid` would.
  if (is_mcap_path(path)) {
    const recording::Recording recording = read_any_recording(path);
    core::PerWheel<core::MotorParams> out;
    for (core::Side side : core::kSides) {
      if (!sysid::has_wheel(recording, side)) {
        throw std::runtime_error(path + ": no " + core::name(side) + " wheel in it");
      }
      const sysid::Identification id = sysid::identify(sysid::wheel_series(recording, side));
      if (!id.usable) {
        std::string why;
        for (const std::string& w : id.warnings) why += (why.empty() ? "" : "; ") + w;
        throw std::runtime_error(path + ": the " + core::name(side) +
                                 " motor cannot be identified from it: " + why);
      }
      out[side] = id.motor;
    }
    return out;
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read it");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not YAML: " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a map with a motors: block");
  if (root["motors"]) return motors_of(root["motors"], path);
  const YAML::Node robot = root["robot"];
  if (robot && robot.IsMap() && robot["motors"]) return motors_of(robot["motors"], path);
  if (robot && robot.IsScalar()) {
    // As load_config: relative to the file that names it.
    const std::filesystem::path robot_path =
        std::filesystem::path(path).parent_path() / robot.as<std::string>();
    return read_motors(robot_path.string());
  }
  throw std::runtime_error(path + ": no motors: block (nor a robot: that has one)");
}

}  // namespace ddsbot::launcher
