// Declarations that nest another table: a section (a map of keys) and a
// per-wheel section (`left` and `right`, each a map of the same keys).
#pragma once

#include <string>
#include <vector>

#include "ddsbot_config/member_path.hpp"
#include "ddsbot_config/param.hpp"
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

// The same for a member std::optional<T>: absent unless given; given, its
// keys are read as declared (required ones are required).
template <auto... M>
auto optional_section(const char* key,
                      const Table<typename MemberPath<M...>::Type::value_type>& (*table)(),
                      const char* description) {
  using Path = MemberPath<M...>;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.set_default = [](typename Path::Owner& s) { Path::get(s).reset(); };
  p.read = [table](const Value& v, typename Path::Owner& s) {
    auto& value = Path::get(s).emplace(table().defaults());
    table().read(MapReader(v), value);
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    if (!Path::get(s)) return;
    out << YAML::Key << key << YAML::Value;
    table().write(*Path::get(s), out);
  };
  p.children = [key, table, description] {
    std::vector<ParamDoc> docs = table().docs(std::string(key) + ".");
    for (ParamDoc& d : docs) {
      if (d.required) d.default_text = "(required in the block)";
      d.required = false;
      d.description += "; " + std::string(description);
    }
    return docs;
  };
  return p;
}

// Every declaration of `table` (of a struct T), as declarations of its owner
// that holds a T at M: one file's keys that fill two structs (the robot
// file's constants beside its hardware block) without declaring them twice.
template <auto M>
std::vector<Param<typename MemberPath<M>::Owner>> lifted(
    const Table<typename MemberPath<M>::Type>& table) {
  using Path = MemberPath<M>;
  using Owner = typename Path::Owner;
  std::vector<Param<Owner>> out;
  for (const auto& inner : table.params()) {
    Param<Owner> p;
    p.key = inner.key;
    p.doc = inner.doc;
    p.read = [read = inner.read](const Value& v, Owner& s) { read(v, Path::get(s)); };
    if (inner.set_default) {
      p.set_default = [set = inner.set_default](Owner& s) { set(Path::get(s)); };
    }
    p.write = [write = inner.write](const Owner& s, YAML::Emitter& e) { write(Path::get(s), e); };
    p.children = inner.children;
    if (inner.text) p.text = [text = inner.text](const Owner& s) { return text(Path::get(s)); };
    out.push_back(std::move(p));
  }
  return out;
}

namespace detail {

template <class T>
void read_wheels(const Value& v, const Table<T>& table, core::PerWheel<T>& out) {
  MapReader wheels(v);
  for (core::Side side : core::kSides) {
    if (auto wheel = wheels.require(core::name(side))) table.read(MapReader(*wheel), out[side]);
  }
  wheels.finish();
}

template <class T>
void write_wheels(const char* key, const Table<T>& table, const core::PerWheel<T>& wheels,
                  YAML::Emitter& out) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (core::Side side : core::kSides) {
    out << YAML::Key << core::name(side) << YAML::Value;
    table.write(wheels[side], out);
  }
  out << YAML::EndMap;
}

}  // namespace detail

// A map with one entry per wheel, `left` and `right`, each read by `table`.
template <auto... M>
auto per_wheel(const char* key, const Table<typename MemberPath<M...>::Type::Element>& (*table)()) {
  using Path = MemberPath<M...>;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.read = [table](const Value& v, typename Path::Owner& s) {
    detail::read_wheels(v, table(), Path::get(s));
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    detail::write_wheels(key, table(), Path::get(s), out);
  };
  p.children = [key, table] { return table().docs(std::string(key) + ".<wheel>."); };
  return p;
}

// The same, for a member std::optional<PerWheel<T>>: absent unless given, and
// then both wheels are required.
template <auto... M>
auto optional_per_wheel(
    const char* key, const Table<typename MemberPath<M...>::Type::value_type::Element>& (*table)(),
    const char* description) {
  using Path = MemberPath<M...>;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.doc.type = "map";
  p.doc.default_text = "absent";
  p.doc.description = description;
  p.set_default = [](typename Path::Owner& s) { Path::get(s).reset(); };
  p.read = [table](const Value& v, typename Path::Owner& s) {
    detail::read_wheels(v, table(), Path::get(s).emplace());
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    if (Path::get(s)) detail::write_wheels(key, table(), *Path::get(s), out);
  };
  // The block is optional as a whole; inside it each key is needed.
  p.children = [key, table, description] {
    std::vector<ParamDoc> docs = table().docs(std::string(key) + ".<wheel>.");
    for (ParamDoc& d : docs) {
      d.required = false;
      d.default_text = "(absent)";
      d.description += "; " + std::string(description);
    }
    return docs;
  };
  return p;
}

}  // namespace ddsbot::config
