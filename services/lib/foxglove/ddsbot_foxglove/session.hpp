// One client's side of the protocol: its subscriptions and its advertised
// channels, and what each of its frames asks for. Replies come back as
// frames; what reaches the graph (a publish, a parameter) goes through the
// Host. No socket, no DDS: the bridge's server owns one per connection.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ddsbot_foxglove/client_queue.hpp"
#include "ddsbot_foxglove/protocol.hpp"

namespace ddsbot::foxglove {

// What a session needs of the bridge.
class Host {
 public:
  virtual ~Host() = default;
  // Every parameter named (all when `names` is empty); unknown names are left out.
  virtual std::vector<Parameter> parameters(const std::vector<std::string>& names) const = 0;
  // "" when applied, else why not.
  virtual std::string set_parameter(const Parameter& parameter) = 0;
  // A client's message on a topic it may publish (see Session's drive topic).
  // "" when taken, else why not (it does not decode, say).
  virtual std::string publish(const std::string& topic, const std::string& encoding,
                              const std::string& payload) = 0;
};

struct SessionPolicy {
  bool allow_drive = false;  // clientPublish: the drive topic only
  std::string drive_topic;   // the one topic a client may publish
  std::vector<std::string> drive_encodings;  // what it may be sent in (json, cdr)
};

class Session {
 public:
  Session(const std::vector<ServerChannel>& channels, SessionPolicy policy, Host& host);

  // The replies to one frame (status messages, parameter values).
  std::vector<Frame> on_text(std::string_view text);
  std::vector<Frame> on_binary(std::string_view bytes);

  // The client's subscription to a server channel, if it has one.
  std::optional<std::uint32_t> subscription_of(std::uint32_t channel_id) const {
    const auto it = by_channel_.find(channel_id);
    if (it == by_channel_.end()) return std::nullopt;
    return it->second;
  }
  std::size_t subscriptions() const { return by_channel_.size(); }
  std::uint64_t refused() const { return refused_; }  // frames answered with an error

 private:
  std::vector<Frame> handle(const ClientOp& op);
  Frame error(const std::string& message);

  std::map<std::uint32_t, const ServerChannel*> channels_;  // by id
  SessionPolicy policy_;
  Host& host_;
  std::map<std::uint32_t, std::uint32_t> by_channel_;       // channel -> subscription
  std::map<std::uint32_t, std::uint32_t> by_subscription_;  // subscription -> channel
  std::map<std::uint32_t, ClientChannel> client_channels_;
  std::uint64_t refused_ = 0;
};

}  // namespace ddsbot::foxglove
