// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), the
// messages a server sends and the client operations it reads, as bytes and
// text only: no socket here. Written against the protocol's public spec
// (github.com/foxglove/ws-protocol, docs/spec.md); no C++ implementation of
// it is packaged in Debian 12. Tested against @foxglove/ws-protocol's client.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ddsbot::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

// Binary opcodes, server to client and client to server.
inline constexpr std::uint8_t kMessageDataOp = 0x01;
inline constexpr std::uint8_t kTimeOp = 0x02;
inline constexpr std::uint8_t kClientMessageDataOp = 0x01;

// The capabilities a server may advertise (the spec's names).
inline constexpr const char* kCapClientPublish = "clientPublish";
inline constexpr const char* kCapParameters = "parameters";
inline constexpr const char* kCapTime = "time";

enum class StatusLevel { info = 0, warning = 1, error = 2 };

struct ServerChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         // cdr | json
  std::string schema_name;      // e.g. ddsbot::msg::WheelState, foxglove.FrameTransform
  std::string schema;           // the IDL text, or a JSON schema
  std::string schema_encoding;  // omgidl | jsonschema
};

struct Parameter {
  std::string name;
  nlohmann::json value;
};

// Server to client.
std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id);
std::string status(StatusLevel level, const std::string& message);
std::string advertise(const std::vector<ServerChannel>& channels);
std::string parameter_values(const std::vector<Parameter>& parameters,
                             const std::optional<std::string>& request_id);
std::string message_data(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                         const std::uint8_t* payload, std::size_t size);
std::string time_frame(std::uint64_t time_ns);

// Client to server.
struct Subscribe {
  struct Entry {
    std::uint32_t id, channel_id;
  };
  std::vector<Entry> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schema_name;
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
struct GetParameters {
  std::vector<std::string> names;  // empty: all
  std::optional<std::string> id;
};
struct SetParameters {
  std::vector<Parameter> parameters;
  std::optional<std::string> id;
};
struct ClientMessage {
  std::uint32_t channel_id = 0;
  std::string payload;
};
// An operation the spec names that this server does not offer (services,
// parameter subscriptions, assets...): answered with a status, not an error.
struct Unsupported {
  std::string op;
};

using ClientOp = std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise,
                              GetParameters, SetParameters, ClientMessage, Unsupported>;

// What a frame from a client says, or why it says nothing.
struct Parsed {
  std::optional<ClientOp> op;
  std::string error;  // set when op is empty
};
Parsed parse_text(std::string_view text);
Parsed parse_binary(std::string_view bytes);

}  // namespace ddsbot::foxglove
