#include "ddsbot_config/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>
#include <utility>

#include "ddsbot_config/closest_key.hpp"
#include "ddsbot_core/text.hpp"

namespace ddsbot::config {
namespace {

// yaml-cpp marks are 0-based and -1 when unknown; errors are 1-based, 0 when unknown.
int one_based(int zero_based) { return zero_based < 0 ? 0 : zero_based + 1; }

std::string format_bound(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

}  // namespace

bool Range::contains(double v) const {
  const bool above = !low || (low_inclusive ? v >= *low : v > *low);
  const bool below = !high || (high_inclusive ? v <= *high : v < *high);
  return above && below;
}

std::string Range::bounds_text() const {
  if (!low && !high) return "any";
  std::string out;
  if (low) out += std::string(low_inclusive ? ">= " : "> ") + format_bound(*low);
  if (low && high) out += " and ";
  if (high) out += std::string(high_inclusive ? "<= " : "< ") + format_bound(*high);
  return out;
}

std::string Range::describe() const { return "must be " + bounds_text(); }

Value::Value(YAML::Node node, std::string path, const Source& source)
    : node_(std::move(node)), path_(std::move(path)), source_(&source) {}

void Value::error(const std::string& message) const { error_at(node_.Mark(), path_, message); }

void Value::error_at(const YAML::Mark& mark, const std::string& path,
                     const std::string& message) const {
  source_->errors->push_back(
      ConfigError{source_->file, one_based(mark.line), one_based(mark.column), path, message});
}

std::string Value::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node_.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

bool Value::expect_map() const {
  if (node_.IsMap() || node_.IsNull()) return true;
  error("expected a map, got " + describe());
  return false;
}

bool Value::expect_sequence() const {
  if (node_.IsSequence() || node_.IsNull()) return true;
  error("expected a sequence, got " + describe());
  return false;
}

std::vector<Value> Value::items() const {
  std::vector<Value> out;
  if (!node_.IsSequence()) return out;
  std::size_t index = 0;
  for (const YAML::Node& item : node_) {
    out.emplace_back(item, path_ + "[" + std::to_string(index) + "]", *source_);
    ++index;
  }
  return out;
}

std::optional<double> Value::number(const Range& range) const {
  double v = 0.0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, v)) {
    error("expected a number, got " + describe());
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error("expected a finite number, got " + describe());
    return std::nullopt;
  }
  if (!range.contains(v)) {
    error(range.describe() + " (got " + node_.Scalar() + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<long long> Value::integer(long long low, std::optional<long long> high) const {
  // Parsed by hand: yaml-cpp's stream conversion reads "010" as octal 8.
  std::string text = node_.IsScalar() ? node_.Scalar() : std::string();
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  const bool out_of_range = ec == std::errc::result_out_of_range && ptr == end;
  if (!node_.IsScalar() || text.empty() || (ec != std::errc() && !out_of_range) || ptr != end) {
    error("expected an integer, got " + describe());
    return std::nullopt;
  }
  if (out_of_range) {
    error("is outside the 64-bit integer range (got " + node_.Scalar() + ")");
    return std::nullopt;
  }
  if (v < low || (high && v > *high)) {
    std::string bounds = "must be >= " + std::to_string(low);
    if (high) bounds += " and <= " + std::to_string(*high);
    error(bounds + " (got " + node_.Scalar() + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> Value::flag() const {
  // Only the YAML 1.2 spellings: "yes", "on" and "y" as booleans surprise people.
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  error("expected true or false, got " + describe());
  return std::nullopt;
}

std::optional<std::string> Value::text(const std::string& expected) const {
  if (node_.IsScalar()) return node_.Scalar();
  error("expected " + expected + ", got " + describe());
  return std::nullopt;
}

std::optional<std::size_t> Value::one_of(const std::vector<std::string>& names) const {
  if (node_.IsScalar()) {
    const auto it = std::find(names.begin(), names.end(), node_.Scalar());
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  }
  error("expected one of: " + core::join(names) + " (got " + describe() + ")");
  return std::nullopt;
}

MapReader::MapReader(const Value& map) : map_(map), ok_(map.expect_map()) {
  const YAML::Node& node = map_.node();
  if (!node.IsMap()) return;
  // Entries by value: yaml-cpp's iterator-> returns a temporary proxy, so a
  // reference into it dangles at the end of the statement.
  for (const auto entry : node) {
    entries_.push_back(Entry{entry.first, entry.second});
    if (entry.first.IsScalar()) first_.emplace(entry.first.Scalar(), entries_.size() - 1);
  }
}

const MapReader::Entry* MapReader::find(const std::string& key) const {
  const auto it = first_.find(key);
  return it == first_.end() ? nullptr : &entries_[it->second];
}

std::string MapReader::child_path(const std::string& key) const {
  return map_.path().empty() ? key : map_.path() + "." + key;
}

void MapReader::mark_known(const std::string& key) {
  if (known_set_.insert(key).second) known_.push_back(key);
}

bool MapReader::has(const std::string& key) const { return find(key) != nullptr; }

std::optional<Value> MapReader::get(const std::string& key) {
  mark_known(key);
  const Entry* entry = find(key);
  if (!entry) return std::nullopt;
  return Value(entry->value, child_path(key), map_.source());
}

std::optional<Value> MapReader::require(const std::string& key) {
  auto v = get(key);
  if (!v && ok_)
    map_.error_at(map_.node().Mark(), child_path(key), "missing required key '" + key + "'");
  return v;
}

void MapReader::reject(const std::string& key, const std::string& message) {
  mark_known(key);
  if (const Entry* entry = find(key)) map_.error_at(entry->key.Mark(), child_path(key), message);
}

void MapReader::finish() {
  std::unordered_set<std::string> seen;
  for (const Entry& entry : entries_) {
    const YAML::Node& key = entry.key;
    if (!key.IsScalar()) {
      map_.error_at(key.Mark(), map_.path(), "expected a key name, got a complex key");
      continue;
    }
    const std::string& name = key.Scalar();
    if (!seen.insert(name).second) {
      map_.error_at(key.Mark(), child_path(name), "duplicate key '" + name + "'");
    } else if (known_set_.count(name) == 0) {
      std::string message = "unknown key '" + name + "'";
      if (auto suggestion = closest_key(name, known_))
        message += "; did you mean '" + *suggestion + "'?";
      map_.error_at(key.Mark(), child_path(name), message);
    }
  }
}

}  // namespace ddsbot::config
