// Table's member templates (included by param.hpp).
#pragma once

#include <algorithm>
#include <stdexcept>

namespace ddsbot::config {

template <class S>
void Table<S>::read(MapReader map, S& out) const {
  // The discriminator first: which other keys belong depends on it. With an
  // invalid one every key is accepted, so one mistake does not cascade.
  std::optional<std::string> kind;
  for (const Param<S>& p : params_) {
    if (p.key != discriminator_) continue;
    if (auto v = map.get(p.key)) {
      const std::size_t errors_before = v->source().errors->size();
      p.read(*v, out);
      if (v->source().errors->size() == errors_before) kind = v->node().Scalar();
    } else if (p.set_default) {
      kind = p.doc.default_text;
    }
  }
  for (const Param<S>& p : params_) {
    if (p.key == discriminator_) continue;
    if (kind && map.has(p.key)) {
      if (auto message = misplaced(p, *kind)) {
        map.reject(p.key, *message);
        continue;
      }
    }
    if (auto v = p.set_default ? map.get(p.key) : map.require(p.key)) p.read(*v, out);
  }
  map.finish();
}

template <class S>
void Table<S>::write(const S& value, YAML::Emitter& out) const {
  std::optional<std::string> kind;
  for (const Param<S>& p : params_) {
    if (p.key == discriminator_ && p.text) kind = p.text(value);
  }
  out << YAML::BeginMap;
  for (const Param<S>& p : params_) {
    if (!kind || p.key == discriminator_ || !misplaced(p, *kind)) p.write(value, out);
  }
  out << YAML::EndMap;
}

template <class S>
std::optional<std::string> Table<S>::misplaced(const Param<S>& p, const std::string& kind) const {
  const auto& kinds = p.doc.applies_to;
  if (kinds.empty() || std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) {
    return std::nullopt;
  }
  std::string used;
  for (const Param<S>& other : params_) {
    const auto& k = other.doc.applies_to;
    if (other.key == discriminator_) continue;
    if (k.empty() || std::find(k.begin(), k.end(), kind) != k.end()) {
      used += (used.empty() ? "" : ", ") + other.key;
    }
  }
  return "key '" + p.key + "' is not used by a '" + kind + "' " + noun_ + "; it uses: " + used;
}

template <class S>
std::vector<ParamDoc> Table<S>::docs(const std::string& prefix) const {
  std::vector<ParamDoc> out;
  for (const Param<S>& p : params_) {
    if (p.children) {
      for (ParamDoc child : p.children()) {
        child.path = prefix + child.path;
        out.push_back(std::move(child));
      }
      continue;
    }
    ParamDoc doc = p.doc;
    doc.path = prefix + doc.path;
    doc.kind_key = discriminator_;
    out.push_back(std::move(doc));
  }
  return out;
}

template <class S>
const ParamDoc& Table<S>::doc(const std::string& key) const {
  for (const Param<S>& p : params_) {
    if (p.key == key) return p.doc;
  }
  throw std::logic_error("no parameter '" + key + "' is declared");
}

}  // namespace ddsbot::config
