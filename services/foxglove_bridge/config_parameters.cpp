#include "config_parameters.hpp"

#include <yaml-cpp/yaml.h>

namespace ddsbot::bridge {

namespace {

nlohmann::json value_of(const YAML::Node& node) {
  if (node.IsSequence()) {
    nlohmann::json list = nlohmann::json::array();
    for (const YAML::Node& item : node) list.push_back(value_of(item));
    return list;
  }
  if (node.IsMap()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& entry : node) object[entry.first.as<std::string>()] = value_of(entry.second);
    return object;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string text = node.Scalar();
  // The YAML's own reading of a plain scalar: a boolean, a number, or text.
  if (node.Tag() != "!") {
    bool b = false;
    if (YAML::convert<bool>::decode(node, b) && (text == "true" || text == "false")) return b;
    long long i = 0;
    if (text.find_first_of(".eE") == std::string::npos && YAML::convert<long long>::decode(node, i)) return i;
    double d = 0;
    if (YAML::convert<double>::decode(node, d)) return d;
  }
  return text;
}

void flatten(const YAML::Node& node, const std::string& key, std::vector<foxglove::Parameter>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string name = entry.first.as<std::string>();
      flatten(entry.second, key.empty() ? name : key + "." + name, out);
    }
    return;
  }
  out.push_back({key, value_of(node)});
}

}  // namespace

std::vector<foxglove::Parameter> config_parameters(const std::string& effective_yaml) {
  std::vector<foxglove::Parameter> out;
  flatten(YAML::Load(effective_yaml), "", out);
  return out;
}

}  // namespace ddsbot::bridge
