// Hardware mode: the serial gateway and the simulated Arduino that stands in
// for the board in CI.
#include <cstdio>

#include "ddsbot_config/list_builders.hpp"
#include "ddsbot_config/param_builders.hpp"
#include "ddsbot_config/section_builders.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_protocol.h"

namespace ddsbot::config {

std::string check_link_budget(const Config& config) {
  // 8N1: ten bits a byte. The frame must be on the wire before the next one
  // is due, or the firmware's loop blocks in Serial.write and skips samples.
  if (!config.hardware) return "";  // reported on its own
  const int baud = config.hardware->baud;
  const double frame_s = 10.0 * protocol::kMaxWire / baud;
  const double period_s = config.robot.sample_period_s;
  if (frame_s < period_s) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "%d baud carries a %d-byte telemetry frame in %.2f ms, longer than the %.2f ms "
                "sample period (robot.sample_period_s): raise the baud rate (1000000 takes "
                "%.2f ms) or lengthen the period",
                baud, protocol::kMaxWire, 1e3 * frame_s, 1e3 * period_s,
                1e3 * 10.0 * protocol::kMaxWire / 1e6);
  return text;
}

const Table<GatewaySection>& gateway_table() {
  static const Table<GatewaySection> table({
      number<&GatewaySection::command_timeout_s>(
          "command_timeout_s", 0.008, Unit{"s"}, Range::above(0.0, 1.0),
          "how long a sample waits for both wheels' commands before the gateway sends what "
          "it has; a wheel whose newest command answers a sample older than this (message "
          "time) gets 0 V"),
      number<&GatewaySection::firmware_watchdog_s>(
          "firmware_watchdog_s", 0.2, Unit{"s"}, Range::between(0.01, 10.0),
          "the firmware sets both motors to 0 without a valid command this long"),
      number<&GatewaySection::hello_timeout_s>(
          "hello_timeout_s", 3.0, Unit{"s"}, Range::above(0.0, 60.0),
          "after opening the port, how long to wait for the firmware (an Uno resets on open)"),
      number<&GatewaySection::link_timeout_s>("link_timeout_s", 0.5, Unit{"s"},
                                              Range::above(0.0, 60.0),
                                              "without telemetry this long the link is down"),
      number<&GatewaySection::reconnect_min_s>("reconnect_min_s", 0.25, Unit{"s"},
                                               Range::above(0.0, 60.0),
                                               "the first wait before opening the port again"),
      number<&GatewaySection::reconnect_max_s>("reconnect_max_s", 2.0, Unit{"s"},
                                               Range::above(0.0, 600.0),
                                               "the wait doubles up to this"),
      number<&GatewaySection::max_outage_s>(
          "max_outage_s", 10.0, Unit{"s"}, Range::above(0.0, 3600.0),
          "the link down this long (wall time: unplugged, a board that never answers) fails "
          "the run, naming the outage; shorter outages are ridden out"),
  });
  return table;
}

const Table<Fault>& fault_table() {
  static const Table<Fault> table(
      {
          choice<&Fault::kind>("kind", FaultKind::unplug,
                               "unplug: the port goes away; reset: the board restarts; garbage: "
                               "random bytes towards the host; drop: bytes are lost; driver: the "
                               "motor driver flags a fault (nSF low) and switches off"),
          number<&Fault::at_s>("at_s", 1.0, Unit{"s"}, Range::between(0.0, 1e6),
                               "when, in simulated time since the simulated Uno started (a "
                               "board reset does not restart it, nor move a fault's end)"),
          used_by(number<&Fault::duration_s>("duration_s", 1.0, Unit{"s"},
                                             Range::above(0.0, 3600.0), "how long it lasts"),
                  {"unplug", "drop", "driver"}),
          used_by(
              integer<&Fault::bytes>("bytes", 200, Unit{""}, 1, 100000, "how many random bytes"),
              {"garbage"}),
      },
      "kind", "fault");
  return table;
}

const Table<SimavrSection>& simavr_table() {
  static const Table<SimavrSection> table({
      text<&SimavrSection::firmware>("firmware", std::string(), TypeName{"path"},
                                     "the firmware ELF; empty: this build's "
                                     "firmware/ddsbot_uno.elf"),
      number<&SimavrSection::motor_step_s>(
          "motor_step_s", 0.00005, Unit{"s"}, Range::between(0.00001, 0.001),
          "the motors and encoders are stepped this often (an edge lands at its exact cycle)"),
      flag<&SimavrSection::mirrored_right>(
          "mirrored_right", true,
          "the right wheel is mounted mirrored, as on the robot: its motor and encoder run the "
          "other way (the robot file's hardware.invert_right_* flags undo it)"),
      item_list<&SimavrSection::faults>("faults", &fault_table, "list of faults", false),
  });
  return table;
}

}  // namespace ddsbot::config
