#include "ddsbot_config/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <system_error>
#include <tuple>
#include <utility>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_config/yaml_reader.hpp"
#include "ddsbot_core/text.hpp"

namespace ddsbot::config {
namespace fs = std::filesystem;

namespace {

// The first kMaxListedErrors errors, a line each, and how many more.
std::string listed_errors(const std::vector<ConfigError>& errors) {
  std::vector<std::string> lines;
  const std::size_t listed = std::min(errors.size(), kMaxListedErrors);
  for (std::size_t i = 0; i < listed; ++i) lines.push_back(errors[i].to_string());
  if (errors.size() > listed) {
    lines.push_back("... and " + std::to_string(errors.size() - listed) + " more errors");
  }
  return core::join(lines, "\n");
}

// The text of a config file, or why it cannot be had. Regular files only:
// a device such as /dev/zero would never end, and yaml-cpp reads a
// directory as an empty document instead of failing.
struct FileText {
  std::optional<std::string> text;
  std::string problem;
};

FileText read_config_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return {std::nullopt, "does not exist"};
  if (!fs::is_regular_file(status)) return {std::nullopt, "is not a regular file"};
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxConfigBytes) {
    return {std::nullopt, "is " + std::to_string(size) + " bytes; a config may have at most " +
                              std::to_string(kMaxConfigBytes)};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, "cannot be read"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return {std::nullopt, "cannot be read"};
  return {text.str(), ""};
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

}  // namespace

// Problems opening the file are reported at the key, problems inside it at
// their place in it.
void read_inline_or_file(const Value& value, const char* what, bool inline_is_map,
                         const std::function<void(const Value&)>& read) {
  if (inline_is_map ? value.node().IsMap() : value.node().IsSequence()) return read(value);
  const auto relative = value.text(std::string("a path to the ") + what + " file, or the " + what +
                                   " " + (inline_is_map ? "as a map" : "as a list"));
  if (!relative) return;
  if (relative->empty()) return value.error("must not be empty");
  const fs::path path = fs::path(value.source().file).parent_path() / *relative;
  const FileText file = read_config_file(path.string());
  if (!file.text)
    return value.error(std::string(what) + " file '" + absolute_path(path) + "' " + file.problem);
  // The other file's errors join the main file's list.
  const Source source{path.string(), value.source().errors};
  if (const auto root = parse(*file.text, source)) read(Value(*root, "", source));
}

namespace {

void read_robot(const Value& robot, Config& out) {
  read_inline_or_file(robot, "robot", true, [&](const Value& v) {
    RobotFile file = robot_file_table().defaults();
    robot_file_table().read(MapReader(v), file);
    out.robot = file.constants;
    out.hardware = file.hardware;
    out.robot_name = file.name;
    const auto place = [&](const YAML::Node& node) {
      return SourcePlace{v.source().file, node.Mark().line + 1, node.Mark().column + 1};
    };
    out.robot_place = place(v.node());
    out.baud_place = out.robot_place;
    if (const YAML::Node hardware = v.node()["hardware"]) {
      out.baud_place = place(hardware);
      if (hardware.IsMap() && hardware["baud"]) out.baud_place = place(hardware["baud"]);
    }
  });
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

// A graph needs exactly one clock in its mode: the service whose end is the
// run's end. (A gateway may be restarted: its time is the firmware's. A
// restarted plant would start its time from 0, and the run then fails.)
void check_graph(const Config& config, std::vector<ConfigError>& errors) {
  std::vector<const ServiceSpec*> clocks;
  for (const ServiceSpec& spec : config.services) {
    if (runs_in_mode(spec, config.mode) && spec.clock) clocks.push_back(&spec);
  }
  if (clocks.size() == 1) return;
  const ServiceSpec* at =
      clocks.empty() ? (config.services.empty() ? nullptr : &config.services.front()) : clocks[1];
  const std::string file = at && !at->file.empty() ? at->file : config.path;
  std::string found = "none";
  if (!clocks.empty()) {
    found.clear();
    for (const ServiceSpec* spec : clocks) found += (found.empty() ? "" : ", ") + spec->name;
  }
  errors.push_back(ConfigError{
      file, at ? at->line : 0, at ? at->column : 0, "services",
      std::string("mode '") + to_string(config.mode) +
          "' needs exactly one service with 'clock: true' (the one whose end ends the run, "
          "such as the plant); found " +
          found});
}

// Across sections, so it cannot be one key's check. Reported in the robot
// file, where its hardware block is (or would be).
void check_hardware(const Config& config, std::vector<ConfigError>& errors) {
  if (config.mode != Mode::hardware) return;
  if (!config.hardware) {
    errors.push_back(ConfigError{
        config.robot_place.file, config.robot_place.line, config.robot_place.column, "hardware",
        "hardware mode needs the robot's hardware: block in its robot file (port, baud and "
        "which wheels are mirrored: invert_left_encoder, invert_right_encoder, "
        "invert_left_motor, invert_right_motor); see config/robot.yaml"});
    return;
  }
  const std::string problem = check_link_budget(config);
  if (problem.empty()) return;
  errors.push_back(ConfigError{config.baud_place.file, config.baud_place.line,
                               config.baud_place.column, "hardware.baud", problem});
}

// Across keys: a server to start needs its address; shared memory alone
// reaches no other host.
void check_dds(const Config& config, const YAML::Node& root, std::vector<ConfigError>& errors) {
  const auto add = [&](const char* key, std::string message) {
    YAML::Mark mark = root.Mark();
    if (root.IsMap() && root["dds"] && root["dds"].IsMap() && root["dds"][key]) {
      mark = root["dds"][key].Mark();
    }
    errors.push_back(ConfigError{config.path, mark.line + 1, mark.column + 1,
                                 std::string("dds.") + key, std::move(message)});
  };
  if (config.dds.start_discovery_server && config.dds.discovery_server.empty()) {
    add("start_discovery_server",
        "true, but dds.discovery_server gives no address to start it on "
        "(IPv4:PORT, such as 192.168.1.20:11811)");
  }
  if (config.dds.transport == DdsTransport::shm &&
      (!config.dds.peers.empty() || !config.dds.discovery_server.empty())) {
    add("transport",
        "shm is shared memory only, which reaches no other host; a graph with dds.peers or "
        "dds.discovery_server needs udp or automatic");
  }
  // Measured, not assumed: the secure default graph over shm alone failed
  // to start 5 times in 24 under stress-ng --cpu 2 (a service never matched;
  // Fast DDS warned "No key material yet" thousands of times), and never
  // over automatic or udp (docs/running.md).
  if (config.dds.transport == DdsTransport::shm && !config.dds.security.keys.empty()) {
    add("transport",
        "shm with dds.security: over shared memory alone Fast DDS 2.9.1's key exchange fails "
        "under load, and a service never matches the others; use automatic or udp");
  }
}

// Across keys: a bridge other machines can reach speaks TLS and asks for a
// token, so that no one on the network watches or drives the robot unasked.
void check_bridge(const Config& config, const YAML::Node& root, std::vector<ConfigError>& errors) {
  const BridgeSection& b = config.bridge;
  const auto mark_of = [&](const char* key) {
    if (root.IsMap() && root["bridge"] && root["bridge"].IsMap() && root["bridge"][key]) {
      return root["bridge"][key].Mark();
    }
    return root.Mark();
  };
  const auto add = [&](const char* key, std::string message) {
    const YAML::Mark mark = mark_of(key);
    errors.push_back(ConfigError{config.path, mark.line + 1, mark.column + 1,
                                 std::string("bridge.") + key, std::move(message)});
  };
  if (b.tls_certificate.empty() != b.tls_key.empty()) {
    add(b.tls_key.empty() ? "tls_certificate" : "tls_key",
        "bridge.tls_certificate and bridge.tls_key go together: give both, or neither");
    return;
  }
  const bool loopback = b.address.rfind("127.", 0) == 0;
  if (loopback || (!b.tls_certificate.empty() && !b.token_file.empty())) return;
  add("address", b.address +
                     " lets other machines reach the bridge: it then needs TLS and a token "
                     "(bridge.tls_certificate, bridge.tls_key, bridge.token_file; see "
                     "docs/security.md), or bind 127.0.0.1");
}

}  // namespace

std::string ConfigError::to_string() const {
  std::string out = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

ConfigErrors::ConfigErrors(std::vector<ConfigError> errors)
    : std::runtime_error(listed_errors(errors)), errors_(std::move(errors)) {}

const std::vector<ConfigError>& ConfigErrors::errors() const { return errors_; }

Param<Config> robot_param() {
  Param<Config> p;
  p.key = "robot";
  p.doc.path = "robot";
  p.doc.type = "path or map";
  p.doc.required = true;
  p.doc.description =
      "the robot file (its constants and how it is connected), relative to this file, or "
      "the same keys inline";
  p.read = [](const Value& v, Config& c) { read_robot(v, c); };
  p.write = [](const Config& c, YAML::Emitter& out) {
    out << YAML::Key << "robot" << YAML::Value;
    robot_file_table().write(RobotFile{c.robot, c.hardware, c.robot_name}, out);
  };
  return p;
}

Config load_config(const std::string& path, const Overrides& overrides) {
  Config config = graph_table().defaults();
  config.path = path;
  std::vector<ConfigError> errors;
  const Source source{path, &errors};
  try {
    const FileText file = read_config_file(path);
    if (!file.text) {
      errors.push_back(ConfigError{path, 0, 0, "", "config file '" + path + "' " + file.problem});
    } else if (const auto root = parse(*file.text, source)) {
      graph_table().read(MapReader(Value(*root, "", source)), config);
      if (overrides.mode) config.mode = *overrides.mode;
      if (errors.empty()) check_graph(config, errors);
      if (errors.empty()) check_hardware(config, errors);
      if (errors.empty()) check_dds(config, *root, errors);
      if (errors.empty()) check_bridge(config, *root, errors);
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

std::string to_yaml(const Config& config) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  graph_table().write(config, out);
  return std::string(out.c_str()) + "\n";
}

}  // namespace ddsbot::config
