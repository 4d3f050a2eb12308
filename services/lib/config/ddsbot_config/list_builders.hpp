// Declarations of lists whose items are maps read by another table, and the
// marking of item keys that only some kinds of item use.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ddsbot_config/member_path.hpp"
#include "ddsbot_config/param.hpp"

namespace ddsbot::config {

// Marks a declaration of a list item as used only by some of its kinds.
template <class P>
P used_by(P param, std::vector<std::string> kinds) {
  param.doc.applies_to = std::move(kinds);
  return param;
}

// A sequence of maps, each read by `table`; `check` sees the finished list
// with the values it came from.
template <auto... M>
auto item_list(const char* key,
               const Table<typename MemberPath<M...>::Type::value_type>& (*table)(),
               const char* type, bool required,
               void (*check)(const Value& list, const std::vector<Value>& items,
                             typename MemberPath<M...>::Type& out) = nullptr) {
  using Path = MemberPath<M...>;
  using Item = typename Path::Type::value_type;
  Param<typename Path::Owner> p;
  p.key = key;
  p.doc.path = key;
  p.doc.type = type;
  if (!required) p.set_default = [](typename Path::Owner& s) { Path::get(s).clear(); };
  p.read = [table, check](const Value& v, typename Path::Owner& s) {
    if (!v.expect_sequence()) return;
    auto& out = Path::get(s);
    out.clear();
    const std::vector<Value> items = v.items();
    for (const Value& item : items) {
      Item value = table().defaults();
      table().read(MapReader(item), value);
      out.push_back(std::move(value));
    }
    if (check) check(v, items, out);
  };
  p.write = [key, table](const typename Path::Owner& s, YAML::Emitter& out) {
    out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const Item& item : Path::get(s)) table().write(item, out);
    out << YAML::EndSeq;
  };
  p.children = [key, table] { return table().docs(std::string(key) + "[]."); };
  return p;
}

}  // namespace ddsbot::config
