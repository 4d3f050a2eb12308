#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config_enums.hpp"
#include "config/section_readers.hpp"

namespace ddsbot::config {
namespace {

struct SegmentField {
  const char* key;
  double SegmentConfig::*field;
  Range range;
};

const std::vector<SegmentField>& segment_fields() {
  static const std::vector<SegmentField> fields{
      {"duration_s", &SegmentConfig::duration_s, Range::positive()},
      {"velocity_rad_s", &SegmentConfig::velocity_rad_s, Range::any()},
      {"from_rad_s", &SegmentConfig::from_rad_s, Range::any()},
      {"to_rad_s", &SegmentConfig::to_rad_s, Range::any()},
      {"low_rad_s", &SegmentConfig::low_rad_s, Range::any()},
      {"high_rad_s", &SegmentConfig::high_rad_s, Range::any()},
      {"period_s", &SegmentConfig::period_s, Range::positive()},
      {"speed_m_s", &SegmentConfig::speed_m_s, Range::any()},
      {"angular_rad_s", &SegmentConfig::angular_rad_s, Range::any()},
  };
  return fields;
}

// A key another segment type uses is more likely a misunderstanding than a
// typo, so it gets its own message listing what this type does use.
const std::vector<std::string>& keys_used_by(SegmentType type) {
  static const std::vector<std::string> wheel{"duration_s", "velocity_rad_s"};
  static const std::vector<std::string> ramp{"duration_s", "from_rad_s", "to_rad_s"};
  static const std::vector<std::string> square{"duration_s", "low_rad_s", "high_rad_s", "period_s"};
  static const std::vector<std::string> straight{"duration_s", "speed_m_s"};
  static const std::vector<std::string> arc{"duration_s", "speed_m_s", "angular_rad_s"};
  static const std::vector<std::string> spin{"duration_s", "angular_rad_s"};
  static const std::vector<std::string> stop{"duration_s"};
  switch (type) {
    case SegmentType::hold:
    case SegmentType::step:
      return wheel;
    case SegmentType::ramp:
      return ramp;
    case SegmentType::square:
      return square;
    case SegmentType::straight:
      return straight;
    case SegmentType::arc:
      return arc;
    case SegmentType::spin:
      return spin;
    case SegmentType::stop:
      break;
  }
  return stop;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

SegmentConfig read_segment(const Value& item) {
  MapReader map(item);
  SegmentConfig out;
  // With an invalid type every segment key is accepted, so that one mistake
  // does not cascade into a "not used" error for each of the other keys.
  bool type_known = true;
  if (auto type = map.get("type")) {
    const auto index = type->one_of(enum_names<SegmentType>());
    if (index) out.type = static_cast<SegmentType>(*index);
    type_known = index.has_value();
  }
  const std::vector<std::string>& used = keys_used_by(out.type);
  for (const SegmentField& f : segment_fields()) {
    if (type_known && map.has(f.key) && std::find(used.begin(), used.end(), f.key) == used.end()) {
      map.reject(f.key, std::string("key '") + f.key + "' is not used by a '" +
                            to_string(out.type) + "' segment; it uses: " + join(used));
    } else {
      map.number(f.key, out.*f.field, f.range);
    }
  }
  map.finish();
  return out;
}

bool valid_service_name(const std::string& name) {
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

// Returns a string only when it is non-empty, reporting an empty one.
std::optional<std::string> non_empty_text(const Value& v) {
  auto s = v.text();
  if (s && s->empty()) {
    v.error("must not be empty");
    return std::nullopt;
  }
  return s;
}

using SeenNames = std::vector<std::pair<std::string, YAML::Mark>>;

void read_service_name(const Value& v, SeenNames& seen, std::string& out) {
  auto name = non_empty_text(v);
  if (!name) return;
  if (!valid_service_name(*name)) {
    v.error("must contain only letters, digits, '_' and '-' (got '" + *name + "')");
    return;
  }
  const auto first =
      std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == *name; });
  if (first != seen.end()) {
    v.error("duplicate service name '" + *name + "' (first used at line " +
            std::to_string(first->second.line + 1) + ", column " +
            std::to_string(first->second.column + 1) + ")");
    return;
  }
  seen.emplace_back(*name, v.node().Mark());
  out = *name;
}

ServiceSpec read_service(const Value& item, SeenNames& seen) {
  MapReader map(item);
  ServiceSpec out;
  if (auto name = map.require("name")) read_service_name(*name, seen, out.name);
  if (auto executable = map.require("executable")) {
    if (auto s = non_empty_text(*executable)) out.executable = *s;
  }
  if (auto args = map.get("args"); args && args->expect_sequence()) {
    for (const Value& arg : args->items()) {
      if (auto s = arg.text()) out.args.push_back(*s);
    }
  }
  map.choice("restart", out.restart, enum_names<RestartPolicy>());
  map.integer("max_restarts", out.max_restarts, 0, 1000);
  map.number("backoff_s", out.backoff_s, Range::non_negative());
  if (auto mode = map.get("only_in_mode")) {
    if (auto i = mode->one_of(enum_names<Mode>())) out.only_in_mode = static_cast<Mode>(*i);
  }
  map.finish();
  return out;
}

}  // namespace

void read_scenario(MapReader map, ScenarioConfig& out) {
  if (auto segments = map.get("segments"); segments && segments->expect_sequence()) {
    for (const Value& item : segments->items()) out.segments.push_back(read_segment(item));
  }
  map.finish();
}

void read_services(const Value& list, std::vector<ServiceSpec>& out) {
  if (!list.expect_sequence()) return;
  if (list.node().size() == 0) {
    list.error("must list at least one service");
    return;
  }
  SeenNames seen;
  for (const Value& item : list.items()) out.push_back(read_service(item, seen));
}

}  // namespace ddsbot::config
