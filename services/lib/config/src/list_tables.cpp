// The sections that are lists: scenario segments and services.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "ddsbot_config/list_builders.hpp"
#include "ddsbot_config/param_builders.hpp"
#include "ddsbot_config/tables.hpp"

namespace ddsbot::config {

namespace {

using core::Segment;
using core::SegmentKind;

void check_services(const Value& list, const std::vector<Value>& items,
                    std::vector<ServiceSpec>& services) {
  if (items.empty()) {
    list.error("must list at least one service");
    return;
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YAML::Mark mark = items[i].node().Mark();
    services[i].line = mark.line + 1;
    services[i].column = mark.column + 1;
    const YAML::Node name = items[i].node().IsMap() ? items[i].node()["name"] : YAML::Node();
    if (!name || !name.IsScalar() || services[i].name.empty()) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (services[j].name != services[i].name) continue;
      const YAML::Mark first = items[j].node()["name"].Mark();
      items[i].error_at(name.Mark(), items[i].path() + ".name",
                        "duplicate service name '" + services[i].name + "' (first used at line " +
                            std::to_string(first.line + 1) + ", column " +
                            std::to_string(first.column + 1) + ")");
      services[i].name.clear();
      break;
    }
  }
}

std::string check_executable(const std::string& name) {
  return name.empty() ? "must not be empty" : "";
}

}  // namespace

std::string check_service_name(const std::string& name) {
  if (name.empty()) return "must not be empty";
  const bool valid = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  return valid ? "" : "must contain only letters, digits, '_' and '-' (got '" + name + "')";
}

const Table<Segment>& segment_table() {
  // Speeds are bounded only as sanity limits; durations so that a scenario
  // stays within what stamps can hold.
  static const Table<Segment> table(
      {
          choice<&Segment::kind>("type", SegmentKind::hold,
                                 "hold/step/ramp/square set both wheels' speed; straight/arc/"
                                 "spin/stop command the body; voltage drives both motors "
                                 "open loop"),
          number<&Segment::duration_s>("duration_s", 1.0, Unit{"s"}, Range::above(0.0, 1e6),
                                       "how long the segment lasts"),
          used_by(number<&Segment::velocity_rad_s>("velocity_rad_s", 0.0, Unit{"rad/s"},
                                                   Range::between(-1000.0, 1000.0),
                                                   "both wheels' speed"),
                  {"hold", "step"}),
          used_by(number<&Segment::from_rad_s>("from_rad_s", 0.0, Unit{"rad/s"},
                                               Range::between(-1000.0, 1000.0),
                                               "speed at the ramp's start"),
                  {"ramp"}),
          used_by(number<&Segment::to_rad_s>("to_rad_s", 0.0, Unit{"rad/s"},
                                             Range::between(-1000.0, 1000.0),
                                             "speed at the ramp's end"),
                  {"ramp"}),
          used_by(number<&Segment::low_rad_s>("low_rad_s", 0.0, Unit{"rad/s"},
                                              Range::between(-1000.0, 1000.0),
                                              "square wave: speed in each period's second half"),
                  {"square"}),
          used_by(number<&Segment::high_rad_s>("high_rad_s", 1.0, Unit{"rad/s"},
                                               Range::between(-1000.0, 1000.0),
                                               "square wave: speed in each period's first half"),
                  {"square"}),
          used_by(number<&Segment::period_s>("period_s", 1.0, Unit{"s"}, Range::above(0.0, 3600.0),
                                             "square wave period"),
                  {"square"}),
          used_by(number<&Segment::speed_m_s>("speed_m_s", 0.0, Unit{"m/s"},
                                              Range::between(-100.0, 100.0), "forward speed"),
                  {"straight", "arc"}),
          used_by(number<&Segment::angular_rad_s>("angular_rad_s", 0.0, Unit{"rad/s"},
                                                  Range::between(-1000.0, 1000.0),
                                                  "yaw rate, counter-clockwise positive"),
                  {"arc", "spin"}),
          // The controller clamps it at robot.battery_v, as any command.
          used_by(number<&Segment::voltage_v>("voltage_v", 0.0, Unit{"V"},
                                              Range::between(-100.0, 100.0),
                                              "both motors' voltage, open loop (no velocity loop)"),
                  {"voltage"}),
      },
      "type", "segment");
  return table;
}

const Table<ScenarioSection>& scenario_table() {
  static const Table<ScenarioSection> table({
      item_list<&ScenarioSection::segments>("segments", &segment_table, "list of segments", false),
  });
  return table;
}

std::string check_host_label(const std::string& host) {
  if (host.empty()) return "";
  return check_service_name(host);
}

const Table<ServiceSpec>& service_table() {
  static const Table<ServiceSpec> table({
      text<&ServiceSpec::name>("name", kRequired, TypeName{"string"},
                               "unique name: log prefix, DDS participant, status",
                               &check_service_name),
      text<&ServiceSpec::executable>("executable", kRequired, TypeName{"string"},
                                     "program, looked up next to the launcher, then on PATH",
                                     &check_executable),
      text_list<&ServiceSpec::args>("args", "extra arguments, after the launcher's own"),
      choice<&ServiceSpec::restart>("restart", RestartPolicy::never,
                                    "on-failure: start it again when it fails; never: a failure "
                                    "ends the run"),
      integer<&ServiceSpec::max_restarts>("max_restarts", 3, Unit{""}, 0, 1000,
                                          "restarts before the launcher gives up"),
      number<&ServiceSpec::backoff_s>("backoff_s", 0.2, Unit{"s"}, Range::between(0.0, 3600.0),
                                      "delay before the first restart; doubles each time"),
      optional_choice<&ServiceSpec::only_in_mode>("only_in_mode", "(every mode)",
                                                  "start it only in this mode"),
      flag<&ServiceSpec::clock>("clock", false,
                                "this service's time is the run's: it ends the run, and each "
                                "mode needs exactly one"),
      flag<&ServiceSpec::control_path>(
          "control_path", false,
          "on the sample -> command path (the controllers, and the scenario whose references "
          "they need; the clock always is): `ddsbot launch --rt` runs it under SCHED_FIFO, "
          "the clock one priority above, and leaves the rest (odometry, recorder) to the "
          "normal scheduler, so that none of them delays the loop"),
      text<&ServiceSpec::host>("host", std::string(), TypeName{"string"},
                               "a graph over several machines: the one it runs on; `ddsbot "
                               "launch --host NAME` starts only those of NAME (empty: started "
                               "without --host only)",
                               &check_host_label),
  });
  return table;
}

// The list inline, or a file holding it, so that graphs that differ only in
// their other sections (the experiments) share one list.
Param<Config> services_param() {
  Param<Config> p = item_list<&Config::services>("services", &service_table,
                                                 "list of services, or a path to a file of one",
                                                 true, &check_services);
  p.read = [list = p.read](const Value& v, Config& c) {
    read_inline_or_file(v, "services", false, [&](const Value& items) {
      list(items, c);
      for (ServiceSpec& spec : c.services) spec.file = items.source().file;
    });
  };
  return p;
}

}  // namespace ddsbot::config
