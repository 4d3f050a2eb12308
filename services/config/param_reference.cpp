#include "config/param_reference.hpp"

#include <charconv>
#include <cstdio>

#include "config/param_builders.hpp"

namespace ddsbot::config {

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string join_names(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : separator) + name;
  return out;
}

std::vector<ParamGroup> param_reference() {
  return {
      {"Graph config", "the file given to `ddsbot launch`, e.g. config/sim.yaml",
       graph_table().docs()},
      {"Robot constants", "the file named by `robot:`, e.g. config/robot.yaml",
       robot_table().docs()},
  };
}

namespace {

std::string default_of(const ParamDoc& doc) { return doc.required ? "required" : doc.default_text; }

std::string details_of(const ParamDoc& doc) {
  std::string text = doc.description;
  if (!doc.applies_to.empty()) text += " (" + join_names(doc.applies_to, ", ") + ")";
  return text;
}

std::string escape_pipes(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string render_reference_text(const std::vector<ParamGroup>& groups) {
  std::string out;
  char line[512];
  for (const ParamGroup& group : groups) {
    out += (out.empty() ? "" : "\n") + group.title + ": " + group.file + "\n";
    std::snprintf(line, sizeof line, "  %-38s %-18s %-10s %-12s %s\n", "key", "type", "default",
                  "unit", "range");
    out += line;
    for (const ParamDoc& doc : group.params) {
      std::snprintf(line, sizeof line, "  %-38s %-18s %-10s %-12s %s\n", doc.path.c_str(),
                    doc.type.c_str(), default_of(doc).c_str(),
                    doc.unit.empty() ? "-" : doc.unit.c_str(),
                    doc.range.empty() ? "-" : doc.range.c_str());
      out += line;
      out += "      " + details_of(doc) + "\n";
    }
  }
  return out;
}

std::string render_reference_markdown(const std::vector<ParamGroup>& groups) {
  std::string out;
  for (const ParamGroup& group : groups) {
    out += (out.empty() ? "" : "\n") + std::string("**") + group.title + "** (" + group.file +
           ")\n\n";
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
