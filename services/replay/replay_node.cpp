#include "replay_node.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>

#include "ddsbot_core/stamp.hpp"
#include "ddsbot_mcap/reader.hpp"
#include "ddsbot_node/clock.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/recorded_topics.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::replay {

using core::Side;

// One replayed topic: a writer of its type, and how to publish recorded bytes.
struct ReplayNode::Publisher {
  std::string topic;
  std::function<void(const mcap::Bytes&)> publish;
  std::function<bool()> acknowledged;
  std::size_t published = 0;
};

// Lockstep: the newest stamp a replayed service has written on one topic.
struct ReplayNode::Answer {
  std::string topic;
  std::function<void()> drain;  // takes what came, updating newest_ns
  std::optional<std::int64_t> newest_ns;
};

namespace {

constexpr auto kFinalDeliveryTimeout = std::chrono::milliseconds(2000);
// Lockstep: an awaited tick goes out again after this long unanswered (wall
// time), the first one sooner: as the plant's (plant_node.cpp).
constexpr std::int64_t kResendAfterNs = 20'000'000;
constexpr std::int64_t kFirstResendAfterNs = 5'000'000;

// Which IDL type each replayable topic carries.
struct Reading final : mcap::Visitor {
  std::map<std::uint16_t, std::string> topics;
  std::map<std::uint16_t, std::string> types;
  std::map<std::uint16_t, std::string> schemas;
  std::function<void(const mcap::Message&, const std::string& topic)> on_sample;
  void on_schema(const mcap::Schema& s) override { schemas[s.id] = s.name; }
  void on_channel(const mcap::Channel& c) override {
    topics[c.id] = c.topic;
    types[c.id] = schemas[c.schema_id];
  }
  void on_message(const mcap::Message& m) override { on_sample(m, topics[m.channel_id]); }
};

}  // namespace

template <class PubSub>
std::unique_ptr<ReplayNode::Publisher> publisher_of(NodeIo& io, const std::string& topic) {
  auto p = std::make_unique<ReplayNode::Publisher>();
  p->topic = topic;
  auto output = std::make_shared<Output<PubSub>>(io.writer<PubSub>(topic));
  p->publish = [output, topic](const mcap::Bytes& bytes) {
    PubSub type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
    std::memcpy(payload.data, bytes.data(), bytes.size());
    payload.length = static_cast<std::uint32_t>(bytes.size());
    typename PubSub::type sample;
    if (!type.deserialize(&payload, &sample)) {
      throw std::runtime_error("a recorded sample of " + topic + " is not a " + type.getName());
    }
    output->write(sample);
  };
  p->acknowledged = [output] { return output->wait_for_acknowledgments(kFinalDeliveryTimeout); };
  return p;
}

template <class PubSub>
std::unique_ptr<ReplayNode::Answer> answer_of(NodeIo& io, const std::string& topic) {
  auto a = std::make_unique<ReplayNode::Answer>();
  a->topic = topic;
  auto input = std::make_shared<Input<PubSub>>(io.reader<PubSub>(topic));
  ReplayNode::Answer* self = a.get();
  a->drain = [input, self] {
    typename PubSub::type sample;
    while (input->take(sample)) {
      const std::int64_t stamp = sample.header().stamp_ns();
      self->newest_ns = std::max(self->newest_ns.value_or(stamp), stamp);
    }
  };
  return a;
}

std::vector<std::string> default_topics() {
  std::vector<std::string> out;
  for (Side side : core::kSides) {
    out.push_back(topics::wheel_state(side));
    out.push_back(topics::wheel_command(side));
  }
  out.push_back(topics::kTickDigest);  // the launcher's summary
  return out;
}

ReplayNode::ReplayNode(ReplayParams params, NodeIo& io) : params_(std::move(params)) {
  if (params_.topics.empty()) params_.topics = default_topics();
  // The types of the recorded topics, from the file (a first pass reads its
  // channels; it is read again, whole, below).
  std::map<std::string, std::string> type_of;
  if (!io.context().describe_only) {
    Reading channels;
    channels.on_sample = [](const mcap::Message&, const std::string&) {};
    mcap::read_file(params_.file, channels, mcap::ReadOptions{true});
    for (const auto& [id, topic] : channels.topics) type_of[topic] = channels.types[id];
  }
  std::map<std::string, std::size_t> index;
  for (const std::string& topic : params_.topics) {
    std::string type = type_of.count(topic) ? type_of[topic] : "";
    if (io.context().describe_only) {
      // Asked only for its topics, without a file: the type a recording has for it.
      for (const topics::RecordedTopic& t : topics::recorded_topics()) {
        if (t.topic == topic) type = t.type_name;
      }
    }
    std::unique_ptr<Publisher> p;
    if (type == "ddsbot::msg::WheelState") p = publisher_of<msg::WheelStatePubSubType>(io, topic);
    if (type == "ddsbot::msg::WheelCommand") p = publisher_of<msg::WheelCommandPubSubType>(io, topic);
    if (type == "ddsbot::msg::WheelSetpoint") p = publisher_of<msg::WheelSetpointPubSubType>(io, topic);
    if (type == "ddsbot::msg::BodyCommand") p = publisher_of<msg::BodyCommandPubSubType>(io, topic);
    if (type == "ddsbot::msg::OdometryEstimate") p = publisher_of<msg::OdometryEstimatePubSubType>(io, topic);
    if (type == "ddsbot::msg::Pose2D") p = publisher_of<msg::Pose2DPubSubType>(io, topic);
    if (type == "ddsbot::msg::LinkHealth") p = publisher_of<msg::LinkHealthPubSubType>(io, topic);
    if (type == "ddsbot::msg::TickDigestBatch") p = publisher_of<msg::TickDigestBatchPubSubType>(io, topic);
    if (!p) {
      throw ConfigRefused("--topics: " + params_.file + " has no replayable topic " + topic +
                          (type.empty() ? "" : " (its type " + type + " is not replayed)"));
    }
    index[topic] = publishers_.size();
    publishers_.push_back(std::move(p));
  }
  for (const std::string& topic : params_.answers) {
    std::string type;
    for (const topics::RecordedTopic& t : topics::recorded_topics()) {
      if (t.topic == topic) type = t.type_name;
    }
    std::unique_ptr<Answer> a;
    if (type == "ddsbot::msg::WheelState") a = answer_of<msg::WheelStatePubSubType>(io, topic);
    if (type == "ddsbot::msg::WheelCommand") a = answer_of<msg::WheelCommandPubSubType>(io, topic);
    if (type == "ddsbot::msg::WheelSetpoint") a = answer_of<msg::WheelSetpointPubSubType>(io, topic);
    if (type == "ddsbot::msg::BodyCommand") a = answer_of<msg::BodyCommandPubSubType>(io, topic);
    if (type == "ddsbot::msg::OdometryEstimate") a = answer_of<msg::OdometryEstimatePubSubType>(io, topic);
    if (type == "ddsbot::msg::Pose2D") a = answer_of<msg::Pose2DPubSubType>(io, topic);
    if (!a) throw ConfigRefused("--answers: " + topic + " is not a per-tick topic of a run");
    answers_.push_back(std::move(a));
  }
  if (io.context().describe_only) return;
  std::vector<bool> is_state(publishers_.size(), false);
  for (Side side : core::kSides) {
    const auto it = index.find(topics::wheel_state(side));
    if (it != index.end()) is_state[it->second] = true;
  }
  Reading reading;
  reading.on_sample = [&](const mcap::Message& m, const std::string& topic) {
    const auto it = index.find(topic);
    if (it != index.end()) {
      samples_.push_back({it->second, m.publish_time_ns, m.data, is_state[it->second]});
    }
  };
  const mcap::ReadReport report = mcap::read_file(params_.file, reading, mcap::ReadOptions{true});
  if (!report.cut.empty()) {
    log::warn("%s is cut at byte %llu: replaying what is whole", params_.file.c_str(),
              static_cast<unsigned long long>(report.whole_bytes));
  }
  // In stamp order (a stable sort keeps the recorded order of equal stamps).
  std::stable_sort(samples_.begin(), samples_.end(),
                   [](const Due& a, const Due& b) { return a.publish_time_ns < b.publish_time_ns; });
  if (!samples_.empty()) first_ns_ = samples_.front().publish_time_ns;
  if (params_.lockstep) {
    log::info("replaying %zu samples of %zu topics from %s in lockstep, awaiting %zu answer "
              "topic(s) after each tick", samples_.size(), publishers_.size(),
              params_.file.c_str(), answers_.size());
  } else {
    log::info("replaying %zu samples of %zu topics from %s at %g times real time",
              samples_.size(), publishers_.size(), params_.file.c_str(), params_.rate);
  }
}

ReplayNode::~ReplayNode() = default;

Node::Clock::time_point ReplayNode::due_at(const Due& due) const {
  const double after_s = static_cast<double>(due.publish_time_ns - first_ns_) * 1e-9 / params_.rate;
  return *started_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after_s));
}

Verdict ReplayNode::start(Clock::time_point now) {
  started_ = now;
  return react(now);
}

Verdict ReplayNode::react(Clock::time_point now) {
  if (!started_) return Verdict::carry_on();
  if (params_.lockstep) return react_lockstep(now);
  while (next_ < samples_.size() && due_at(samples_[next_]) <= now) {
    Publisher& p = *publishers_[samples_[next_].publisher];
    p.publish(samples_[next_].data);
    ++p.published;
    ++next_;
  }
  return next_ >= samples_.size() ? Verdict::finished() : Verdict::carry_on();
}

bool ReplayNode::answered() const {
  if (!awaited_ns_) return true;
  for (const auto& a : answers_) {
    if (!a->newest_ns || *a->newest_ns < *awaited_ns_) return false;
  }
  return true;
}

void ReplayNode::publish_range(std::size_t begin, std::size_t end, bool again) {
  for (std::size_t i = begin; i < end; ++i) {
    Publisher& p = *publishers_[samples_[i].publisher];
    p.publish(samples_[i].data);
    if (!again) ++p.published;
  }
}

Verdict ReplayNode::react_lockstep(Clock::time_point now) {
  for (const auto& a : answers_) a->drain();
  while (answered()) {
    awaited_ns_.reset();
    if (next_ >= samples_.size()) return Verdict::finished();
    // One tick: every sample of the next stamp, in recorded order.
    const std::uint64_t stamp = samples_[next_].publish_time_ns;
    bool holds_state = false;
    tick_begin_ = next_;
    while (next_ < samples_.size() && samples_[next_].publish_time_ns == stamp) {
      holds_state = holds_state || samples_[next_].is_tick;
      ++next_;
    }
    tick_end_ = next_;
    publish_range(tick_begin_, tick_end_, false);
    if (holds_state && !answers_.empty()) {
      awaited_ns_ = static_cast<std::int64_t>(stamp);
      waited_since_ns_ = to_ns(now);
      resend_at_ns_ = waited_since_ns_ + (ticks_ == 0 ? kFirstResendAfterNs : kResendAfterNs);
      ++ticks_;
    }
  }
  // As the plant does: the replayed services read their states best effort,
  // so a tick they never got (the first, before every endpoint matched; one
  // lost on the wire) goes out again; a state they already answered they
  // answer again, and odometry pairs each tick once.
  if (to_ns(now) >= resend_at_ns_) {
    publish_range(tick_begin_, tick_end_, true);
    ++resends_;
    resend_at_ns_ = to_ns(now) + kResendAfterNs;
  }
  const double waited_s = static_cast<double>(to_ns(now) - waited_since_ns_) * 1e-9;
  if (waited_s < params_.answer_timeout_s) return Verdict::carry_on();
  std::string missing;
  for (const auto& a : answers_) {
    if (!a->newest_ns || *a->newest_ns < *awaited_ns_) missing += (missing.empty() ? "" : ", ") + a->topic;
  }
  return Verdict::failed("replay --lockstep: no answer on " + missing + " to the tick at t=" +
                         std::to_string(static_cast<double>(*awaited_ns_) * 1e-9) + " s within " +
                         std::to_string(params_.answer_timeout_s) + " s");
}

std::optional<Node::Clock::time_point> ReplayNode::deadline() const {
  if (!started_ || next_ >= samples_.size()) return std::nullopt;
  if (params_.lockstep) {
    if (!awaited_ns_) return std::nullopt;
    return time_point_at_ns(
        std::min(resend_at_ns_, waited_since_ns_ + core::to_ns(params_.answer_timeout_s)));
  }
  return due_at(samples_[next_]);
}

void ReplayNode::finish() {
  // The last samples must reach every reader before this process goes.
  bool delivered = true;
  for (const auto& p : publishers_) delivered = p->acknowledged() && delivered;
  if (!delivered) log::warn("some readers did not acknowledge the last samples");
}

std::vector<std::string> ReplayNode::report() const {
  std::vector<std::string> lines;
  for (const auto& p : publishers_) {
    lines.push_back("replayed " + std::to_string(p->published) + " samples of " + p->topic);
  }
  if (resends_ > 0) {
    lines.push_back(std::to_string(resends_) + " tick(s) sent again, unanswered for " +
                    std::to_string(kResendAfterNs / 1'000'000) + " ms (a sample lost, or a " +
                    "service not yet matched)");
  }
  return lines;
}

}  // namespace ddsbot::replay
