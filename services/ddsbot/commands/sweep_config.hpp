// One sweep run's config: the swept sweep's effective config (robot
// constants inline) with each swept key set to the run's value.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ddsbot::launcher {

struct KeyValue {
  std::string key;    // controller.kp_v_s_per_rad, scenario.segments[1].velocity_rad_s
  std::string value;  // as YAML: 2.5, 17, true
};

// `effective_yaml` with each key set. A key names maps by name and list
// items by [index]; a missing map key is added (the loader then says whether
// it may be there), a list item that is not there is an error: throws
// std::invalid_argument naming the key and how long the list is.
std::string with_values(const std::string& effective_yaml, const std::vector<KeyValue>& values);

}  // namespace ddsbot::launcher
