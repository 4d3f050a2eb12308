#include "ddsbot_foxglove/protocol.hpp"

#include <cstring>

namespace ddsbot::foxglove {

using nlohmann::json;

namespace {

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

std::uint32_t get_le32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 4; i-- > 0;) v = (v << 8) | static_cast<std::uint8_t>(bytes[at + i]);
  return v;
}

// The id a client gave a request: the spec says string; a number is taken too.
std::optional<std::string> request_id(const json& j) {
  if (!j.contains("id")) return std::nullopt;
  const json& id = j["id"];
  if (id.is_string()) return id.get<std::string>();
  return id.dump();
}

std::uint32_t id_at(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > UINT32_MAX) {
    throw std::invalid_argument(std::string(key) + " must be an integer from 0 to 2^32-1");
  }
  return v.get<std::uint32_t>();
}

std::vector<std::uint32_t> ids_at(const json& j, const char* key) {
  std::vector<std::uint32_t> out;
  const json& list = j.at(key);
  if (!list.is_array()) throw std::invalid_argument(std::string(key) + " must be an array");
  for (const json& v : list) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > UINT32_MAX) {
      throw std::invalid_argument(std::string(key) + " must hold integers from 0 to 2^32-1");
    }
    out.push_back(v.get<std::uint32_t>());
  }
  return out;
}

std::string text_at(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_string()) throw std::invalid_argument(std::string(key) + " must be a string");
  return v.get<std::string>();
}

ClientOp op_of(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("a message must be a JSON object");
  const std::string op = text_at(j, "op");
  if (op == "subscribe") {
    Subscribe s;
    for (const json& e : j.at("subscriptions")) s.subscriptions.push_back({id_at(e, "id"), id_at(e, "channelId")});
    return s;
  }
  if (op == "unsubscribe") return Unsubscribe{ids_at(j, "subscriptionIds")};
  if (op == "advertise") {
    ClientAdvertise a;
    for (const json& c : j.at("channels")) {
      a.channels.push_back({id_at(c, "id"), text_at(c, "topic"), text_at(c, "encoding"),
                            c.contains("schemaName") ? text_at(c, "schemaName") : std::string()});
    }
    return a;
  }
  if (op == "unadvertise") return ClientUnadvertise{ids_at(j, "channelIds")};
  if (op == "getParameters") {
    GetParameters g;
    for (const json& n : j.at("parameterNames")) {
      if (!n.is_string()) throw std::invalid_argument("parameterNames must hold strings");
      g.names.push_back(n.get<std::string>());
    }
    g.id = request_id(j);
    return g;
  }
  if (op == "setParameters") {
    SetParameters s;
    for (const json& p : j.at("parameters")) {
      s.parameters.push_back({text_at(p, "name"), p.contains("value") ? p["value"] : json()});
    }
    s.id = request_id(j);
    return s;
  }
  return Unsupported{op};
}

}  // namespace

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", capabilities},
              {"supportedEncodings", supported_encodings},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string status(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string advertise(const std::vector<ServerChannel>& channels) {
  json list = json::array();
  for (const ServerChannel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string parameter_values(const std::vector<Parameter>& parameters,
                             const std::optional<std::string>& request_id) {
  json list = json::array();
  for (const Parameter& p : parameters) list.push_back({{"name", p.name}, {"value", p.value}});
  json out{{"op", "parameterValues"}, {"parameters", list}};
  if (request_id) out["id"] = *request_id;
  return out.dump();
}

std::string message_data(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                         const std::uint8_t* payload, std::size_t size) {
  std::string out;
  out.reserve(1 + 4 + 8 + size);
  out.push_back(static_cast<char>(kMessageDataOp));
  put_le(out, subscription_id, 4);
  put_le(out, log_time_ns, 8);
  out.append(reinterpret_cast<const char*>(payload), size);
  return out;
}

std::string time_frame(std::uint64_t time_ns) {
  std::string out;
  out.push_back(static_cast<char>(kTimeOp));
  put_le(out, time_ns, 8);
  return out;
}

Parsed parse_text(std::string_view text) {
  try {
    return Parsed{op_of(json::parse(text)), {}};
  } catch (const json::parse_error& e) {
    return Parsed{std::nullopt, std::string("not JSON: ") + e.what()};
  } catch (const std::exception& e) {
    return Parsed{std::nullopt, e.what()};
  }
}

Parsed parse_binary(std::string_view bytes) {
  if (bytes.empty()) return Parsed{std::nullopt, "an empty binary message"};
  const auto op = static_cast<std::uint8_t>(bytes[0]);
  if (op != kClientMessageDataOp) {
    return Parsed{std::nullopt, "binary opcode " + std::to_string(op) + " is not offered"};
  }
  if (bytes.size() < 5) {
    return Parsed{std::nullopt, "a client message of " + std::to_string(bytes.size()) +
                                    " bytes: shorter than its 5-byte opcode and channel id"};
  }
  return Parsed{ClientMessage{get_le32(bytes, 1), std::string(bytes.substr(5))}, {}};
}

}  // namespace ddsbot::foxglove
