#include "bridge_node.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ddsbot_config/live_tunable.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::bridge {

using core::Side;
using nlohmann::json;

namespace {

// The token of bridge.token_file: its first line, without surrounding blanks.
// Short tokens are refused, since anyone who guesses it may watch (and, with
// bridge.allow_drive, drive) the robot.
constexpr std::size_t kMinTokenLength = 16;
std::string read_token(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  if (!file || !std::getline(file, line)) {
    throw ConfigRefused("bridge.token_file " + path + " cannot be read");
  }
  const std::size_t first = line.find_first_not_of(" \t\r");
  const std::size_t last = line.find_last_not_of(" \t\r");
  const std::string token = first == std::string::npos ? "" : line.substr(first, last - first + 1);
  if (token.size() < kMinTokenLength) {
    throw ConfigRefused("bridge.token_file " + path + ": its token has " +
                        std::to_string(token.size()) + " characters; it needs " +
                        std::to_string(kMinTokenLength) +
                        " or more (such as the output of `openssl rand -hex 16`)");
  }
  return token;
}

// Foxglove's 3D panel keeps the newest scene; once a second is enough for a
// client that joins late to see the robot.
constexpr auto kScenePeriod = std::chrono::seconds(1);

template <class Sample, class PubSub>
bool decode(const std::vector<std::uint8_t>& cdr, Sample& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  return type.deserialize(&payload, &sample);
}

// A body twist a client sent: ddsbot's own fields, or a geometry_msgs/Twist
// as Foxglove's teleop panel sends it (linear.x, angular.z).
std::optional<std::pair<double, double>> twist_of_json(const std::string& text, std::string& why) {
  try {
    const json j = json::parse(text);
    if (j.contains("linear_m_s") || j.contains("angular_rad_s")) {
      return std::make_pair(j.value("linear_m_s", 0.0), j.value("angular_rad_s", 0.0));
    }
    if (j.contains("linear") || j.contains("angular")) {
      const double v = j.contains("linear") ? j["linear"].value("x", 0.0) : 0.0;
      const double w = j.contains("angular") ? j["angular"].value("z", 0.0) : 0.0;
      return std::make_pair(v, w);
    }
    why = "expected {\"linear_m_s\": V, \"angular_rad_s\": W} or a Twist {linear: {x}, angular: {z}}";
  } catch (const std::exception& e) {
    why = std::string("not a JSON twist: ") + e.what();
  }
  return std::nullopt;
}

}  // namespace

BridgeNode::BridgeNode(BridgeParams params, NodeIo& io) : params_(std::move(params)), io_(io) {
  wall_offset_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch() -
                        Clock::now().time_since_epoch())
                        .count();
  // Best effort: a live view may lose a sample on the wire, and a reliable
  // reader would cost every writer acknowledgements and wake-ups on the
  // graph's side (dds::Channel::latest). In lockstep the per-tick topics
  // come in the live batches, already thinned to bridge.max_rate_hz by
  // their writers: copying every sample for the bridge cost a lockstep run
  // more than the bridge itself (docs/performance.md, the bridge's own
  // batches).
  std::optional<FromBatches> batches;
  if (params_.from_batches) batches = FromBatches{topics::kLiveBatch, 0};
  tap_ = std::make_unique<TopicTap>(io, topics::recorded_topics(), nullptr, dds::Channel::latest,
                                    batches);
  for (std::size_t i = 0; i < tap_->topics().size(); ++i) {
    const topics::RecordedTopic& t = tap_->topics()[i];
    channels_.push_back({static_cast<std::uint32_t>(i + 1), t.topic, topics::kMessageEncoding,
                         t.type_name, std::string(topics::schema_of(t.type_name)),
                         topics::kSchemaEncoding});
    if (t.topic == topics::wheel_state(Side::left)) left_state_ = i;
    if (t.topic == topics::wheel_state(Side::right)) right_state_ = i;
    if (t.topic == topics::kOdometry) odometry_ = i;
    if (t.topic == topics::kGroundTruth) truth_ = i;
    if (t.topic == topics::kParameterChange) change_ = i;
    if (t.topic == topics::kTickDigest) digest_ = i;
  }
  const core::RateLimiter rate = core::RateLimiter::for_stream(params_.bridge.max_rate_hz);
  rates_.assign(tap_->topics().size(), rate);
  odometry_frame_rate_ = rate;
  truth_frame_rate_ = rate;
  channels_.push_back({kFirstJsonChannel, kTransformTopic, "json", kFrameTransformSchemaName,
                       frame_transform_schema(), "jsonschema"});
  channels_.push_back({kFirstJsonChannel + 1, kSceneTopic, "json", kSceneUpdateSchemaName,
                       scene_update_schema(), "jsonschema"});
  if (params_.bridge.allow_drive) body_ = io.writer<msg::BodyCommandPubSubType>(topics::kBodyCommand);
  changes_ = io.writer<msg::ParameterChangePubSubType>(topics::kParameterChange);
  io.wake_on(wake_);
  trace_ = io.trace(
      "connections,samples_forwarded,samples_thinned,frames_sent,frames_dropped,client_frames_refused,body_commands,"
      "latency_frames,latency_p50_us,latency_p99_us,latency_max_us");
  if (io.context().describe_only) return;

  ServerOptions options;
  options.address = params_.bridge.address;
  options.port = params_.bridge.port;
  options.client_queue_messages = static_cast<std::size_t>(params_.bridge.client_queue_messages);
  options.name = "ddsbot" + (io.context().run_id.empty() ? std::string() : " run " + io.context().run_id);
  options.capabilities = {foxglove::kCapParameters};
  if (params_.bridge.allow_drive) options.capabilities.push_back(foxglove::kCapClientPublish);
  if (params_.lockstep) options.capabilities.push_back(foxglove::kCapTime);
  options.page_html = params_.page_html;
  options.tls_certificate = params_.bridge.tls_certificate;
  options.tls_key = params_.bridge.tls_key;
  if (!params_.bridge.token_file.empty()) options.token = read_token(params_.bridge.token_file);
  foxglove::SessionPolicy policy;
  policy.allow_drive = params_.bridge.allow_drive;
  policy.drive_topic = topics::kBodyCommand;
  policy.drive_encodings = {"json", topics::kMessageEncoding};
  server_ = std::make_unique<WsServer>(options, channels_, policy, static_cast<foxglove::Host&>(*this));
  try {
    server_->start();
  } catch (const std::exception& e) {
    throw ConfigRefused(std::string("bridge: ") + e.what() +
                        (options.tls_certificate.empty()
                             ? " (bridge.address, bridge.port; is another run's bridge there?)"
                             : ""));
  }
  const bool tls = !options.tls_certificate.empty();
  const std::string token = options.token.empty() ? "" : "?token=...";
  log::info("Foxglove bridge on %s://%s:%d/%s, the live page at %s://%s:%d/%s; %s",
            tls ? "wss" : "ws", options.address.c_str(), options.port, token.c_str(),
            tls ? "https" : "http", options.address.c_str(), options.port, token.c_str(),
            params_.bridge.allow_drive ? "clients may drive (bridge.allow_drive: true)"
                                       : "clients only watch (bridge.allow_drive: false)");
}

BridgeNode::~BridgeNode() {
  if (server_) server_->stop();
}

Verdict BridgeNode::start(Clock::time_point now) { return react(now); }

Verdict BridgeNode::react(Clock::time_point now) {
  wake_.set_trigger_value(false);
  const auto log_time = static_cast<std::uint64_t>(now.time_since_epoch().count() + wall_offset_ns_);
  if (server_) {
    const std::int64_t now_ns = now.time_since_epoch().count();
    tap_->drain([&](const TappedSample& sample) { forward(sample, log_time, now_ns); });
    if (now >= next_scene_) {
      publish_scene(log_time);
      next_scene_ = now + kScenePeriod;
    }
    // Simulated time, once for all this react took: a lockstep batch brings
    // 85 ticks at once, and the clients need only the newest.
    if (params_.lockstep && newest_stamp_ns_ > time_sent_ns_) {
      server_->publish_time(static_cast<std::uint64_t>(newest_stamp_ns_));
      time_sent_ns_ = newest_stamp_ns_;
    }
    server_->send_queued();
  }
  drive();
  io_.mark_active();
  return Verdict::carry_on();
}

std::optional<Node::Clock::time_point> BridgeNode::deadline() const { return next_scene_; }

void BridgeNode::forward(const TappedSample& sample, std::uint64_t log_time_ns,
                         std::int64_t now_ns) {
  if (rates_[sample.topic].admit(now_ns)) {
    const auto channel = static_cast<std::uint32_t>(sample.topic + 1);
    server_->publish(channel, log_time_ns, sample.cdr->data(), sample.cdr->size(),
                     sample.written_ns);
    ++forwarded_;
  } else {
    ++thinned_;
  }
  // What the bridge itself follows (time, parameters) takes every sample
  // it gets. The run's time from the wheel states, and from the tick
  // digests too (a batch's stamp is its last tick's): in lockstep they come
  // every 64 ticks, while the live batches' thinned wheel states may come
  // 50 ms of wall time late, several seconds of a fast run, more than the
  // lead a client's parameter change is given (config::live_change_lead_s).
  if (sample.topic == left_state_ || sample.topic == right_state_ || sample.topic == digest_) {
    if (sample.stamp_ns > newest_stamp_ns_) newest_stamp_ns_ = sample.stamp_ns;
  } else if (sample.topic == change_) {
    // A change from anyone (ddsbot set, this bridge): what clients read now.
    msg::ParameterChange c;
    if (!decode<msg::ParameterChange, msg::ParameterChangePubSubType>(*sample.cdr, c)) return;
    std::lock_guard<std::mutex> lock(parameters_mutex_);
    for (foxglove::Parameter& p : params_.parameters) {
      if (p.name == c.key()) p.value = c.value();
    }
  } else if ((sample.topic == odometry_ || sample.topic == truth_) &&
             (sample.topic == odometry_ ? odometry_frame_rate_ : truth_frame_rate_).admit(now_ns) &&
             server_->wanted(kFirstJsonChannel)) {
    PlanarPose pose;
    if (sample.topic == odometry_) {
      msg::OdometryEstimate e;
      if (!decode<msg::OdometryEstimate, msg::OdometryEstimatePubSubType>(*sample.cdr, e)) return;
      pose = {e.x_m(), e.y_m(), e.phi_rad()};
    } else {
      msg::Pose2D p;
      if (!decode<msg::Pose2D, msg::Pose2DPubSubType>(*sample.cdr, p)) return;
      pose = {p.x_m(), p.y_m(), p.phi_rad()};
    }
    const std::string text = frame_transform(
        sample.stamp_ns, sample.topic == odometry_ ? kOdometryFrame : kTruthFrame, pose);
    server_->publish(kFirstJsonChannel, log_time_ns, reinterpret_cast<const std::uint8_t*>(text.data()),
                     text.size());
  }
}

void BridgeNode::publish_scene(std::uint64_t log_time_ns) {
  for (const bool truth : {false, true}) {
    const std::string text = scene_update(newest_stamp_ns_, truth ? kTruthFrame : kOdometryFrame,
                                          params_.robot, truth);
    server_->publish(kFirstJsonChannel + 1, log_time_ns,
                     reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  }
}

void BridgeNode::drive() {
  std::vector<msg::BodyCommand> commands;
  std::vector<foxglove::Parameter> changes;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    commands.swap(inbox_);
    changes.swap(changes_inbox_);
  }
  for (const foxglove::Parameter& p : changes) {
    msg::ParameterChange change;
    change.header().seq(change_seq_++);
    change.header().stamp_ns(newest_stamp_ns_ +
                             core::to_ns(config::live_change_lead_s(params_.lockstep)));
    change.key(p.name);
    change.value(p.value.get<double>());
    change.source("bridge");
    changes_.write(change);
    log::info("%s = %g from t=%.3f s (a client's setParameters)", p.name.c_str(), change.value(),
              core::to_s(change.header().stamp_ns()));
  }
  if (!body_) return;
  for (msg::BodyCommand& c : commands) {
    // Stamped in message time: the newest tick the bridge has seen.
    c.header().seq(body_seq_++);
    c.header().stamp_ns(newest_stamp_ns_);
    body_->write(c);
    ++driven_;
  }
}

std::vector<foxglove::Parameter> BridgeNode::parameters(const std::vector<std::string>& names) const {
  std::lock_guard<std::mutex> lock(parameters_mutex_);
  if (names.empty()) return params_.parameters;
  std::vector<foxglove::Parameter> out;
  for (const std::string& name : names) {
    for (const foxglove::Parameter& p : params_.parameters) {
      if (p.name == name) out.push_back(p);
    }
  }
  return out;
}

std::string BridgeNode::set_parameter(const foxglove::Parameter& parameter) {
  if (!config::is_live_tunable(parameter.name)) {
    return "not live-tunable (a restart with the changed config applies it)";
  }
  if (!parameter.value.is_number()) return "expected a number";
  double value = 0;
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", parameter.value.get<double>());
  const std::string problem = config::check_live_value(parameter.name, text, value);
  // The session names the key already.
  const std::string named = parameter.name + ": ";
  if (!problem.empty()) return problem.rfind(named, 0) == 0 ? problem.substr(named.size()) : problem;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    changes_inbox_.push_back({parameter.name, value});
  }
  wake_.set_trigger_value(true);
  return "";
}

std::string BridgeNode::publish(const std::string& topic, const std::string& encoding,
                                const std::string& payload) {
  if (!body_ || topic != topics::kBodyCommand) return "not a topic a client may publish";
  msg::BodyCommand command;
  if (encoding == "json") {
    std::string why;
    const auto twist = twist_of_json(payload, why);
    if (!twist) return why;
    command.linear_m_s(twist->first);
    command.angular_rad_s(twist->second);
  } else {
    const std::vector<std::uint8_t> bytes(payload.begin(), payload.end());
    if (!decode<msg::BodyCommand, msg::BodyCommandPubSubType>(bytes, command)) {
      return "not a CDR ddsbot::msg::BodyCommand";
    }
  }
  if (!std::isfinite(command.linear_m_s()) || !std::isfinite(command.angular_rad_s())) {
    return "a speed that is not a finite number";
  }
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    inbox_.push_back(command);
  }
  wake_.set_trigger_value(true);
  return "";
}

void BridgeNode::shutdown() {
  // Whoever was driving, the robot stops with the bridge.
  if (body_ && driven_ > 0) {
    msg::BodyCommand stop;
    stop.header().seq(body_seq_++);
    stop.header().stamp_ns(newest_stamp_ns_);
    body_->write(stop);
  }
  if (!server_) return;
  server_->stop();
  const ServerStats s = server_->stats();
  trace_.row({static_cast<double>(s.connections), static_cast<double>(forwarded_),
              static_cast<double>(thinned_),
              static_cast<double>(s.sent), static_cast<double>(s.dropped),
              static_cast<double>(s.refused), static_cast<double>(driven_),
              static_cast<double>(s.latency_count), static_cast<double>(s.latency_p50_ns) * 1e-3,
              static_cast<double>(s.latency_p99_ns) * 1e-3, static_cast<double>(s.latency_max_ns) * 1e-3});
}

std::string BridgeNode::status_detail() const {
  if (!server_) return {};
  const ServerStats s = server_->stats();
  // Changes at most every 1000 forwarded samples, so the status does not
  // go out on every tick.
  return std::to_string(s.clients) + " client(s), " + std::to_string(s.dropped / 1000 * 1000) + "+ dropped, " +
         std::to_string(forwarded_ / 1000 * 1000) + "+ forwarded";
}

std::vector<std::string> BridgeNode::report() const {
  if (!server_) return {};
  const ServerStats s = server_->stats();
  return {"bridge: " + std::to_string(s.connections) + " connection(s), " +
          std::to_string(forwarded_) + " samples forwarded, " + std::to_string(thinned_) +
          " kept back by bridge.max_rate_hz, " + std::to_string(s.sent) +
          " frames sent, " + std::to_string(s.dropped) + " dropped for slow clients, " +
          std::to_string(s.refused) + " client frames refused, " + std::to_string(driven_) +
          " body commands from clients; sample -> frame p50 " +
          std::to_string(s.latency_p50_ns / 1000) + " us, p99 " +
          std::to_string(s.latency_p99_ns / 1000) + " us over " + std::to_string(s.latency_count) +
          " frames"};
}

}  // namespace ddsbot::bridge
