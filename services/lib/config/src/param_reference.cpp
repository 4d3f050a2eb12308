#include "ddsbot_config/param_reference.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ddsbot_config/param_builders.hpp"

namespace ddsbot::config {

std::string format_number(double value) {
  char buffer[40];
  // Whole numbers as such ("14", "10000000"), others in the fewest digits
  // that read back as the same double ("0.035", "0.0001", "0.30000000000000004").
  if (std::fabs(value) < 1e15 && value == std::floor(value)) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::vector<ParamGroup> param_reference() {
  return {
      {"Graph config", "the file given to `ddsbot launch`, e.g. config/sim.yaml",
       graph_table().docs()},
      {"Robot file",
       "the file named by `robot:`, e.g. config/robot.yaml: the robot's constants and how it is "
       "connected",
       robot_file_table().docs()},
  };
}

namespace {

std::string default_of(const ParamDoc& doc) { return doc.required ? "required" : doc.default_text; }

std::string details_of(const ParamDoc& doc) {
  std::string text = doc.description;
  if (!doc.applies_to.empty()) text += " (" + core::join(doc.applies_to, ", ") + ")";
  return text;
}

std::string escape_pipes(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string render_reference_text(const std::vector<ParamGroup>& groups) {
  // One key per entry: "key = default unit  (type, range)", then what it means.
  std::string out;
  for (const ParamGroup& group : groups) {
    out += (out.empty() ? "" : "\n") + group.title + ": " + group.file + "\n";
    for (const ParamDoc& doc : group.params) {
      std::string head =
          "  " + doc.path + (doc.required ? " (required)" : " = " + doc.default_text);
      if (!doc.unit.empty()) head += " " + doc.unit;
      head += "   [" + doc.type + (doc.range.empty() ? "" : ", " + doc.range) + "]";
      out += head + "\n      " + details_of(doc) + "\n";
    }
  }
  return out;
}

std::string render_reference_markdown(const std::vector<ParamGroup>& groups) {
  std::string out;
  for (const ParamGroup& group : groups) {
    out +=
        (out.empty() ? "" : "\n") + std::string("**") + group.title + "** (" + group.file + ")\n\n";
    out += "| key | type | default | unit | range | description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const ParamDoc& doc : group.params) {
      out += "| `" + doc.path + "` | " + escape_pipes(doc.type) + " | " + default_of(doc) + " | " +
             doc.unit + " | " + doc.range + " | " + escape_pipes(details_of(doc)) + " |\n";
    }
  }
  return out;
}

}  // namespace ddsbot::config
