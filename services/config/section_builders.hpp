// Declarations that nest another table: a section (a map of keys) and a
// per-wheel section (`left` and `right`, each a map of the same keys).
#pragma once

#include <string>

#include "config/member_path.hpp"
#include "config/param.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::config {

// A nested map read by another table. Required when every key in it is.
template <auto... M>
auto section(const char* key, const Table<typename MemberPath<M...>::Type>& (*table)(),
             bool required = false) {
  using Path = MemberPath<M...>;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  if (!required) {
    p.set_default = [table](typename Path::Owner& s) { Path::get(s) = table().defaults(); };
  }
  p.read = [table](const Value& v, typename Path::Owner& s) {
    table().read(MapReader(v), Path::get(s));
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value;
    table().write(Path::get(s), out);
  };
  p.children = [key, table] { return table().docs(std::string(key) + "."); };
  return p;
}

// A map with one entry per wheel, `left` and `right`, each read by `table`.
template <auto... M>
auto per_wheel(const char* key, const Table<typename MemberPath<M...>::Type::Element>& (*table)()) {
  using Path = MemberPath<M...>;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.read = [table](const Value& v, typename Path::Owner& s) {
    MapReader wheels(v);
    for (core::Side side : core::kSides) {
      if (auto wheel = wheels.require(core::name(side))) {
        table().read(MapReader(*wheel), Path::get(s)[side]);
      }
    }
    wheels.finish();
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    for (core::Side side : core::kSides) {
      out << YAML::Key << core::name(side) << YAML::Value;
      table().write(Path::get(s)[side], out);
    }
    out << YAML::EndMap;
  };
  p.children = [key, table] { return table().docs(std::string(key) + ".<wheel>."); };
  return p;
}

}  // namespace ddsbot::config
