// The kinds of declaration. Each is a function template over the member path
// where the value lives: number<&PlantSection::command_timeout_s>(...).
#pragma once

#include <string>
#include <vector>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/member_path.hpp"
#include "ddsbot_config/param.hpp"
#include "ddsbot_core/text.hpp"

namespace ddsbot::config {

// A declaration's unit ("s", "rad/(V*s)", "" for none) and a text key's
// type ("path", "IPv4:PORT"): distinct types, so that one given in the
// other's place, or a description in either's, does not compile.
struct Unit {
  const char* text;
};
struct TypeName {
  const char* text;
};

// Shortest text that reads back as the same double ("0.035", "1e-04").
std::string format_number(double value);

namespace detail {
template <class Path, class T>
Param<typename Path::Owner> leaf(const char* key, const Default<T>& def, std::string type,
                                 std::string default_text, const char* unit,
                                 const char* description) {
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.doc.type = std::move(type);
  p.doc.required = !def.value.has_value();
  p.doc.default_text = def.value ? std::move(default_text) : "";
  p.doc.unit = unit;
  p.doc.description = description;
  return p;
}

template <class Path>
void set_default(Param<typename Path::Owner>& p, const Default<typename Path::Type>& def) {
  if (def.value) p.set_default = [v = *def.value](typename Path::Owner& s) { Path::get(s) = v; };
}
}  // namespace detail

template <auto... M>
auto number(const char* key, Default<double> def, Unit unit, Range range, const char* description) {
  using Path = MemberPath<M...>;
  auto p = detail::leaf<Path>(key, def, "number", def.value ? format_number(*def.value) : "",
                              unit.text, description);
  detail::set_default<Path>(p, def);
  p.doc.range = range.bounds_text();
  p.doc.bounds = range;
  p.read = [range](const Value& v, typename Path::Owner& s) {
    if (auto n = v.number(range)) Path::get(s) = *n;
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << format_number(Path::get(s));
  };
  return p;
}

// `check` returns an error message for a value within range but not allowed, or "".
template <auto... M>
auto integer(const char* key, Default<long long> def, Unit unit, long long low, long long high,
             const char* description, std::string (*check)(long long) = nullptr) {
  using Path = MemberPath<M...>;
  using T = typename Path::Type;
  auto p = detail::leaf<Path>(key, def, "integer", def.value ? std::to_string(*def.value) : "",
                              unit.text, description);
  const Range range{static_cast<double>(low), true, static_cast<double>(high), true};
  p.doc.range = ">= " + std::to_string(low) + " and <= " + std::to_string(high);
  p.doc.bounds = range;
  p.doc.integral = true;
  if (def.value) {
    p.set_default = [v = *def.value](typename Path::Owner& s) { Path::get(s) = static_cast<T>(v); };
  }
  p.read = [low, high, check](const Value& v, typename Path::Owner& s) {
    auto n = v.integer(low, high);
    if (!n) return;
    if (check) {
      const std::string problem = check(*n);
      if (!problem.empty()) return v.error(problem);
    }
    Path::get(s) = static_cast<T>(*n);
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << std::to_string(Path::get(s));
  };
  return p;
}

template <auto... M>
auto flag(const char* key, Default<bool> def, const char* description) {
  using Path = MemberPath<M...>;
  auto p = detail::leaf<Path>(key, def, "bool", def.value && *def.value ? "true" : "false", "",
                              description);
  detail::set_default<Path>(p, def);
  p.read = [](const Value& v, typename Path::Owner& s) {
    if (auto b = v.flag()) Path::get(s) = *b;
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << (Path::get(s) ? "true" : "false");
  };
  return p;
}

// An enumeration, spelt as enum_names<Enum>() says.
template <auto... M>
auto choice(const char* key, Default<typename MemberPath<M...>::Type> def,
            const char* description) {
  using Path = MemberPath<M...>;
  using Enum = typename Path::Type;
  const std::vector<std::string>& names = enum_names<Enum>();
  auto p = detail::leaf<Path>(key, def, core::join(names, " | "),
                              def.value ? to_string(*def.value) : "", "", description);
  detail::set_default<Path>(p, def);
  p.read = [&names](const Value& v, typename Path::Owner& s) {
    if (auto i = v.one_of(names)) Path::get(s) = static_cast<Enum>(*i);
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << to_string(Path::get(s));
  };
  p.text = [](const typename Path::Owner& s) { return std::string(to_string(Path::get(s))); };
  return p;
}

// An enumeration that may be left unset (std::optional<Enum>).
template <auto... M>
auto optional_choice(const char* key, const char* unset_text, const char* description) {
  using Path = MemberPath<M...>;
  using Enum = typename Path::Type::value_type;
  const std::vector<std::string>& names = enum_names<Enum>();
  auto p = detail::leaf<Path>(key, Default<typename Path::Type>(std::nullopt),
                              core::join(names, " | "), unset_text, "", description);
  p.set_default = [](typename Path::Owner& s) { Path::get(s).reset(); };
  p.read = [&names](const Value& v, typename Path::Owner& s) {
    if (auto i = v.one_of(names)) Path::get(s) = static_cast<Enum>(*i);
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    if (Path::get(s)) out << YAML::Key << key << YAML::Value << to_string(*Path::get(s));
  };
  return p;
}

// A string; `check` returns an error message for a bad one, or "".
template <auto... M>
auto text(const char* key, Default<std::string> def, TypeName type, const char* description,
          std::string (*check)(const std::string&) = nullptr) {
  using Path = MemberPath<M...>;
  auto p = detail::leaf<Path>(key, def, type.text, def.value ? "\"" + *def.value + "\"" : "", "",
                              description);
  detail::set_default<Path>(p, def);
  p.read = [check](const Value& v, typename Path::Owner& s) {
    auto t = v.text();
    if (!t) return;
    if (check) {
      const std::string problem = check(*t);
      if (!problem.empty()) return v.error(problem);
    }
    Path::get(s) = *t;
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << Path::get(s);
  };
  return p;
}

template <auto... M>
auto text_list(const char* key, const char* description,
               std::string (*check)(const std::string&) = nullptr) {
  using Path = MemberPath<M...>;
  auto p = detail::leaf<Path>(key, Default<std::vector<std::string>>(std::vector<std::string>()),
                              "list of strings", "[]", "", description);
  p.set_default = [](typename Path::Owner& s) { Path::get(s).clear(); };
  p.read = [check](const Value& v, typename Path::Owner& s) {
    if (!v.expect_sequence()) return;
    std::vector<std::string>& out = Path::get(s);
    out.clear();
    for (const Value& item : v.items()) {
      auto t = item.text();
      if (!t) continue;
      if (check) {
        const std::string problem = check(*t);
        if (!problem.empty()) {
          item.error(problem);
          continue;
        }
      }
      out.push_back(*t);
    }
  };
  p.write = [key](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& item : Path::get(s)) out << YAML::DoubleQuoted << item;
    out << YAML::EndSeq;
  };
  return p;
}

}  // namespace ddsbot::config
