#include "commands/sweep_config.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace ddsbot::launcher {

namespace {

struct Step {
  std::string name;  // a map key, or "" for a list index
  std::size_t index = 0;
};

std::vector<Step> steps_of(const std::string& key) {
  std::vector<Step> steps;
  std::string name;
  const auto flush = [&] {
    if (!name.empty()) steps.push_back({name, 0});
    name.clear();
  };
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (key[i] == '.') {
      flush();
    } else if (key[i] == '[') {
      flush();
      const std::size_t close = key.find(']', i);
      const std::string digits = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        throw std::invalid_argument(key + ": a list index is [N], N from 0");
      }
      steps.push_back({"", std::stoul(digits)});
      i = close;
    } else {
      name += key[i];
    }
  }
  flush();
  return steps;
}

// yaml-cpp's nodes are handles: assigning through `at` changes `root`.
void set(YAML::Node root, const std::string& key, const std::string& value) {
  const std::vector<Step> steps = steps_of(key);
  YAML::Node at = root;
  std::string walked;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const Step& step = steps[s];
    const bool last = s + 1 == steps.size();
    YAML::Node next;
    if (step.name.empty()) {
      if (!at.IsSequence() || step.index >= at.size()) {
        throw std::invalid_argument(key + ": " + walked + " has " +
                                    std::to_string(at.IsSequence() ? at.size() : 0) +
                                    " items, no [" + std::to_string(step.index) + "]");
      }
      next = at[step.index];
      walked += "[" + std::to_string(step.index) + "]";
    } else {
      if (at.IsDefined() && !at.IsNull() && !at.IsMap()) {
        throw std::invalid_argument(key + ": " + walked + " is not a map");
      }
      next = at[step.name];
      walked += (walked.empty() ? "" : ".") + step.name;
    }
    if (last) {
      next = YAML::Load(value);
    } else {
      at.reset(next);
    }
  }
}

}  // namespace

std::string with_values(const std::string& effective_yaml, const std::vector<KeyValue>& values) {
  YAML::Node root = YAML::Load(effective_yaml);
  for (const KeyValue& kv : values) set(root, kv.key, kv.value);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace ddsbot::launcher
