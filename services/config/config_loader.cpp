#include "config/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <tuple>
#include <utility>

#include "config/config_enums.hpp"
#include "config/section_readers.hpp"
#include "config/yaml_reader.hpp"

namespace ddsbot::config {
namespace fs = std::filesystem;

namespace {

std::string join_lines(const std::vector<ConfigError>& errors) {
  std::string out;
  for (const ConfigError& e : errors) out += (out.empty() ? "" : "\n") + e.to_string();
  return out;
}

// nullopt when the file cannot be read; checked apart from parsing because
// yaml-cpp reads a directory as an empty document instead of failing.
std::optional<std::string> read_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

// Parses `text`; a syntax error is reported at its position and yields nullopt.
std::optional<YAML::Node> parse(const std::string& text, const Source& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line < 0 ? 0 : e.mark.line + 1;
    const int column = e.mark.column < 0 ? 0 : e.mark.column + 1;
    source.errors->push_back(ConfigError{source.file, line, column, "", e.msg});
  }
  return std::nullopt;
}

std::string absolute_path(const fs::path& p) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  return ec ? p.string() : absolute.lexically_normal().string();
}

// `robot` is the value of the main file's `robot:` key; problems opening the
// robot file are reported there, problems inside it at their place in it.
void read_robot_file(const Value& robot, const std::string& main_path, RobotConfig& out) {
  const auto relative = robot.text("a path to the robot constants file");
  if (!relative) return;
  if (relative->empty()) {
    robot.error("must not be empty");
    return;
  }
  const fs::path path = fs::path(main_path).parent_path() / *relative;
  const auto text = read_file(path.string());
  if (!text) {
    robot.error("cannot open robot constants file '" + absolute_path(path) + "'");
    return;
  }
  const Source source{path.string(), robot.source().errors};
  if (const auto root = parse(*text, source)) read_robot(MapReader(Value(*root, "", source)), out);
}

void read_main(const YAML::Node& root, const Source& source, Config& config) {
  MapReader top(Value(root, "", source));
  if (!top.ok()) return;
  top.choice("mode", config.mode, enum_names<Mode>());
  if (auto robot = top.require("robot")) read_robot_file(*robot, config.path, config.robot);
  read_dds(top.map("dds"), config.domain_id);
  read_plant(top.map("plant"), config.plant);
  read_controller(top.map("controller"), config.controller);
  read_odometry(top.map("odometry"), config.odometry);
  read_scenario(top.map("scenario"), config.scenario);
  read_run(top.map("run"), config.run);
  if (auto services = top.require("services")) read_services(*services, config.services);
  top.finish();
}

// Errors are found section by section (unknown keys last); listing them in
// file order, main file first, reads like a compiler's output.
void sort_errors(const std::string& main_path, std::vector<ConfigError>& errors) {
  std::vector<std::string> files{main_path};
  for (const ConfigError& e : errors) {
    if (std::find(files.begin(), files.end(), e.file) == files.end()) files.push_back(e.file);
  }
  const auto rank = [&](const ConfigError& e) {
    return std::find(files.begin(), files.end(), e.file) - files.begin();
  };
  std::stable_sort(errors.begin(), errors.end(), [&](const ConfigError& a, const ConfigError& b) {
    return std::make_tuple(rank(a), a.line, a.column) < std::make_tuple(rank(b), b.line, b.column);
  });
}

}  // namespace

std::string ConfigError::to_string() const {
  std::string out = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

ConfigErrors::ConfigErrors(std::vector<ConfigError> errors)
    : std::runtime_error(join_lines(errors)), errors_(std::move(errors)) {}

const std::vector<ConfigError>& ConfigErrors::errors() const { return errors_; }

Config load_config(const std::string& path) {
  Config config;
  config.path = path;
  std::vector<ConfigError> errors;
  const Source source{path, &errors};
  try {
    if (const auto text = read_file(path)) {
      if (const auto root = parse(*text, source)) read_main(*root, source, config);
    } else {
      errors.push_back(ConfigError{path, 0, 0, "", "cannot open config file '" + path + "'"});
    }
  } catch (const YAML::Exception& e) {
    // Not expected (every node access is checked), but a yaml-cpp exception
    // must still come out as a ConfigErrors, as documented.
    errors.push_back(ConfigError{path, 0, 0, "", std::string("internal error: ") + e.what()});
  }
  if (!errors.empty()) {
    sort_errors(path, errors);
    throw ConfigErrors(std::move(errors));
  }
  return config;
}

}  // namespace ddsbot::config
