// One declaration per parameter, in the manner of PX4's module parameter YAML
// and ros2's generate_parameter_library: the key, its C++ home (a core type or
// enum, used directly), the default, the unit, the range and a one-line
// description. The validator, the defaults, the written-out effective config
// and the reference (`ddsbot params`, docs/configuration.md) all come from these.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ddsbot_config/yaml_reader.hpp"

namespace ddsbot::config {

// What the reference says about one key.
struct ParamDoc {
  std::string path;          // from the top of its file: "plant.noise.power"
  std::string type;          // "number", "integer", "bool", "string", "lockstep | realtime", ...
  std::string default_text;  // empty when required
  bool required = false;
  std::string unit;
  std::string range;  // "> 0 and <= 3600"
  std::string description;
  std::optional<Range> bounds;  // numbers and integers, so tests can probe each bound
  bool integral = false;
  std::vector<std::string> applies_to;  // list items: the kinds that use it (empty: all)
  std::string kind_key;                 // list items: the key that names the kind ("type")
};

struct RequiredTag {};
inline constexpr RequiredTag kRequired{};

// A declaration's default, or kRequired for a key without one.
template <class T>
struct Default {
  Default(T v) : value(std::move(v)) {}  // NOLINT: implicit on purpose, reads like the value
  Default(RequiredTag) {}                // NOLINT
  std::optional<T> value;
};

template <class S>
struct Param {
  std::string key;
  ParamDoc doc;                                         // path relative to the table
  std::function<void(const Value&, S&)> read;           // the key is present in the file
  std::function<void(S&)> set_default;                  // empty: the key is required
  std::function<void(const S&, YAML::Emitter&)> write;  // key and value, or nothing if unset
  std::function<std::vector<ParamDoc>()> children;      // a nested table's docs, relative
  std::function<std::string(const S&)> text;            // an enumeration's spelling
};

// The declarations of one section (or one list item) of a file.
template <class S>
class Table {
 public:
  explicit Table(std::vector<Param<S>> params, std::string discriminator = "",
                 std::string noun = "")
      : params_(std::move(params)),
        discriminator_(std::move(discriminator)),
        noun_(std::move(noun)) {}

  S defaults() const {
    S value{};
    for (const Param<S>& p : params_) {
      if (p.set_default) p.set_default(value);
    }
    return value;
  }

  // Reads every declared key present in `map` into `out`, reports required
  // keys that are missing, then every unknown key.
  void read(MapReader map, S& out) const;

  // Writes every key, but for list items only those their kind uses.
  void write(const S& value, YAML::Emitter& out) const;

  // Every key, nested ones flattened, with paths starting with `prefix`.
  std::vector<ParamDoc> docs(const std::string& prefix = "") const;
  const ParamDoc& doc(const std::string& key) const;
  const std::vector<Param<S>>& params() const { return params_; }

 private:
  // A list item of a kind that does not use `p`: its message, else nullopt.
  std::optional<std::string> misplaced(const Param<S>& p, const std::string& kind) const;

  std::vector<Param<S>> params_;
  std::string discriminator_;  // "type" for segments: which keys apply depends on it
  std::string noun_;           // "segment", for messages about the discriminator
};

}  // namespace ddsbot::config

#include "ddsbot_config/param_table_impl.hpp"
