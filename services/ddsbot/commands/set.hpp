// `ddsbot set CONFIG KEY VALUE... --run-id ID [--at-s T]`: change live-tunable
// keys (the controllers' gains, the setpoint timeout, the limits) in a
// running graph. Each change goes out on ddsbot/parameters/change, stamped
// with the message time it applies from (T, or a moment after the run's
// newest wheel state), so both controllers apply it at the same tick; the
// recorder records it, the bridge shows it. A value outside its declared
// range is refused with the message `ddsbot check` gives, nothing sent.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::launcher {

struct SetRequest {
  std::string config_path;
  std::vector<std::string> pairs;  // KEY VALUE KEY VALUE ...
  std::string run_id;
  std::optional<double> at_s;
  std::optional<int> domain_id;
  double timeout_s = 10.0;
};

CLI::App* add_set_command(CLI::App& app, SetRequest& request);
int run_set(const SetRequest& request);

}  // namespace ddsbot::launcher
