// Typed, validating access to a yaml-cpp document. Every read that fails
// records a ConfigError at the offending node and leaves the target value
// untouched, so one pass over the file finds every mistake instead of
// stopping at the first.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "ddsbot_config/config_loader.hpp"

namespace ddsbot::config {

// The file being read and where its errors go. Must outlive the Values made from it.
struct Source {
  std::string file;
  std::vector<ConfigError>* errors = nullptr;
};

// Allowed values of a floating-point setting; an unset bound is open.
struct Range {
  std::optional<double> low;
  bool low_inclusive = true;
  std::optional<double> high;
  bool high_inclusive = true;

  static Range any() { return {}; }
  static Range positive(std::optional<double> max = std::nullopt) {
    return {0.0, false, max, true};
  }
  static Range non_negative() { return {0.0, true, std::nullopt, true}; }

  static Range between(double low, double high) { return {low, true, high, true}; }
  static Range above(double low, double high) { return {low, false, high, true}; }

  bool contains(double v) const;
  std::string bounds_text() const;  // e.g. "> 0 and <= 1"; "any" when open
  std::string describe() const;     // e.g. "must be > 0 and <= 1"
};

// One node plus the key path that leads to it, for error messages.
class Value {
 public:
  Value(YAML::Node node, std::string path, const Source& source);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const Source& source() const { return *source_; }

  void error(const std::string& message) const;  // at this node's position
  void error_at(const YAML::Mark& mark, const std::string& path, const std::string& message) const;

  // A null node (a key with nothing after it) counts as an empty map or
  // sequence: commenting out a section's contents should not be an error.
  bool expect_map() const;
  bool expect_sequence() const;
  std::vector<Value> items() const;  // sequence elements, paths "path[i]"

  // Each returns nullopt after reporting an error.
  std::optional<double> number(const Range& range = Range::any()) const;
  std::optional<long long> integer(long long low, std::optional<long long> high) const;
  std::optional<bool> flag() const;
  std::optional<std::string> text(const std::string& expected = "a string") const;
  std::optional<std::size_t> one_of(const std::vector<std::string>& names) const;

  std::string describe() const;  // what the node is, for "got ...": "'fast'", "a map"

 private:
  YAML::Node node_;
  std::string path_;
  const Source* source_;
};

// Reads a map's keys by name and, in finish(), reports every key nobody asked
// for, which is how typos surface instead of being silently ignored. The map
// is indexed once, so a file with many keys costs time linear in their number.
class MapReader {
 public:
  explicit MapReader(const Value& map);

  bool ok() const { return ok_; }  // it is a map (or null); otherwise an error was reported
  const Value& value() const { return map_; }

  bool has(const std::string& key) const;
  std::optional<Value> get(const std::string& key);      // marks the key as known
  std::optional<Value> require(const std::string& key);  // also reports it missing
  // Marks `key` as known but reports it, at the key, as misplaced.
  void reject(const std::string& key, const std::string& message);

  // Reports unknown keys (with a spelling suggestion) and duplicate keys.
  void finish();

 private:
  struct Entry {
    YAML::Node key;
    YAML::Node value;
  };
  const Entry* find(const std::string& key) const;  // the first entry named `key`
  std::string child_path(const std::string& key) const;
  void mark_known(const std::string& key);

  Value map_;
  bool ok_;
  std::vector<Entry> entries_;                          // in file order
  std::unordered_map<std::string, std::size_t> first_;  // key -> its first entry
  std::vector<std::string> known_;                      // in the order asked, for suggestions
  std::unordered_set<std::string> known_set_;
};

}  // namespace ddsbot::config
