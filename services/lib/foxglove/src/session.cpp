#include "ddsbot_foxglove/session.hpp"

#include <algorithm>
#include <type_traits>

namespace ddsbot::foxglove {

Session::Session(const std::vector<ServerChannel>& channels, SessionPolicy policy, Host& host)
    : policy_(std::move(policy)), host_(host) {
  for (const ServerChannel& c : channels) channels_[c.id] = &c;
}

Frame Session::error(const std::string& message) {
  ++refused_;
  return Frame{false, status(StatusLevel::error, message)};
}

std::vector<Frame> Session::on_text(std::string_view text) {
  const Parsed parsed = parse_text(text);
  if (!parsed.op) return {error("bad message: " + parsed.error)};
  return handle(*parsed.op);
}

std::vector<Frame> Session::on_binary(std::string_view bytes) {
  const Parsed parsed = parse_binary(bytes);
  if (!parsed.op) return {error("bad binary message: " + parsed.error)};
  return handle(*parsed.op);
}

std::vector<Frame> Session::handle(const ClientOp& op) {
  std::vector<Frame> out;
  if (const auto* s = std::get_if<Subscribe>(&op)) {
    for (const Subscribe::Entry& e : s->subscriptions) {
      if (!channels_.count(e.channel_id)) {
        out.push_back(error("subscribe: no channel " + std::to_string(e.channel_id)));
      } else if (by_subscription_.count(e.id)) {
        out.push_back(error("subscribe: subscription id " + std::to_string(e.id) + " is taken"));
      } else if (by_channel_.count(e.channel_id)) {
        out.push_back(error("subscribe: channel " + std::to_string(e.channel_id) +
                            " is already subscribed (subscription " +
                            std::to_string(by_channel_[e.channel_id]) + ")"));
      } else {
        by_channel_[e.channel_id] = e.id;
        by_subscription_[e.id] = e.channel_id;
      }
    }
  } else if (const auto* u = std::get_if<Unsubscribe>(&op)) {
    for (std::uint32_t id : u->subscription_ids) {
      const auto it = by_subscription_.find(id);
      if (it == by_subscription_.end()) {
        out.push_back(error("unsubscribe: no subscription " + std::to_string(id)));
        continue;
      }
      by_channel_.erase(it->second);
      by_subscription_.erase(it);
    }
  } else if (const auto* a = std::get_if<ClientAdvertise>(&op)) {
    for (const ClientChannel& c : a->channels) {
      if (!policy_.allow_drive) {
        out.push_back(error("advertise " + c.topic +
                            ": this bridge takes no client messages (bridge.allow_drive: false)"));
      } else if (c.topic != policy_.drive_topic) {
        out.push_back(error("advertise " + c.topic + ": a client may publish " +
                            policy_.drive_topic + " only"));
      } else if (std::find(policy_.drive_encodings.begin(), policy_.drive_encodings.end(),
                           c.encoding) == policy_.drive_encodings.end()) {
        out.push_back(error("advertise " + c.topic + ": encoding " + c.encoding +
                            " is not taken (json or cdr)"));
      } else {
        client_channels_[c.id] = c;
      }
    }
  } else if (const auto* ua = std::get_if<ClientUnadvertise>(&op)) {
    for (std::uint32_t id : ua->channel_ids) {
      if (client_channels_.erase(id) == 0) {
        out.push_back(error("unadvertise: no client channel " + std::to_string(id)));
      }
    }
  } else if (const auto* m = std::get_if<ClientMessage>(&op)) {
    const auto it = client_channels_.find(m->channel_id);
    if (it == client_channels_.end()) {
      out.push_back(error("message on client channel " + std::to_string(m->channel_id) +
                          ", which was not advertised (or was refused)"));
    } else {
      const std::string why = host_.publish(it->second.topic, it->second.encoding, m->payload);
      if (!why.empty()) out.push_back(error("message on " + it->second.topic + ": " + why));
    }
  } else if (const auto* g = std::get_if<GetParameters>(&op)) {
    out.push_back(Frame{false, parameter_values(host_.parameters(g->names), g->id)});
  } else if (const auto* sp = std::get_if<SetParameters>(&op)) {
    std::vector<std::string> names;
    for (const Parameter& p : sp->parameters) {
      const std::string why = host_.set_parameter(p);
      if (!why.empty()) out.push_back(error("setParameters " + p.name + ": " + why));
      names.push_back(p.name);
    }
    // The spec: the values after the change, when the request has an id.
    if (sp->id) out.push_back(Frame{false, parameter_values(host_.parameters(names), sp->id)});
  } else if (const auto* x = std::get_if<Unsupported>(&op)) {
    out.push_back(error("op " + x->op + " is not offered by this bridge"));
  }
  return out;
}

}  // namespace ddsbot::foxglove
