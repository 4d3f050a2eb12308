#include "recorder_node.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>
#include <utility>

#include "ddsbot_node/topics.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"
#include "ddsbot_node/recorded_topics.hpp"
#include "recording_export.hpp"

namespace ddsbot::recorder {

using namespace topics;  // the recorded topics, their schemas and the metadata names

using core::Side;
namespace files = recording;

// What a topic tells the recorder (the tap's topic of the same index).
struct RecorderNode::Stream {
  bool per_tick = false;  // its header.seq is the wheel-state tick it answers
  std::optional<std::uint64_t> last_seq;
};

namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

RecorderNode::RecorderNode(RecorderParams params, NodeIo& io)
    : params_(std::move(params)), io_(io), sequences_(params_.settings.from_the_first_tick) {
  wall_offset_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch() -
                        Clock::now().time_since_epoch())
                        .count();
  // Asked only for its topics (--print-io), it leaves the folder alone.
  if (!io.context().describe_only) claim_folder();
  // The control path's topics, which every graph has, from the first tick.
  const auto control_path = [](const RecordedTopic& t) {
    for (Side side : core::kSides) {
      if (t.topic == wheel_state(side) || t.topic == wheel_command(side)) return true;
    }
    return false;
  };
  std::optional<FromBatches> batches;
  if (params_.batch_writers) batches = FromBatches{kRecorderBatch, *params_.batch_writers};
  tap_ = std::make_unique<TopicTap>(io, recorded_topics(), control_path, dds::Channel::stream,
                                    batches);
  for (const RecordedTopic& t : tap_->topics()) {
    auto stream = std::make_unique<Stream>();
    stream->per_tick = t.topic == kOdometry || t.topic == kGroundTruth ||
                       t.topic == wheel_command(Side::left) || t.topic == wheel_command(Side::right);
    streams_.push_back(std::move(stream));
  }
  progress_ = io.writer<msg::RecorderProgressPubSubType>(topics::kRecorderProgress);
  if (!io.context().describe_only) {
    log::info("recording into %s%s", mcap_path().c_str(),
              params_.lossless ? " (lossless: a lost sample fails the run)" : "");
  }
}

RecorderNode::~RecorderNode() = default;

std::string RecorderNode::mcap_path() const {
  return (std::filesystem::path(params_.out_dir) / files::kMcapFile).string();
}

void RecorderNode::claim_folder() {
  claim_ = std::make_unique<PathClaim>(files::kFolderClaim, params_.out_dir);
  if (!claim_->claimed()) {
    throw ConfigRefused("--out: another recorder is recording into " + params_.out_dir +
                        " (`ddsbot launch --out` records its own run: give `ddsbot record` "
                        "another folder)");
  }
  const std::string refused =
      files::check_out_folder(params_.out_dir, params_.run_id, params_.force);
  if (!refused.empty()) throw ConfigRefused("--out: " + refused);
  std::filesystem::create_directories(params_.out_dir);  // throws with the reason
}

void RecorderNode::on_state(Side side, std::uint64_t seq, std::uint64_t writer) {
  const SequenceTracker::Arrival arrival = sequences_.on_state(side, seq, writer);
  if (!has_state_) {
    has_state_ = true;
    open_file();
  }
  const std::size_t lost = sequences_.states_lost();
  if (lost == lost_said_) return;
  lost_said_ = lost;
  // Said as it happens, not only at the end (at most once a second).
  if (!loss_log_.allow()) return;
  const SequenceTracker& sequence = sequences_.wheel(side);
  if (arrival == SequenceTracker::Arrival::gap) {
    log::warn("lost the %s wheel's states seq %llu..%llu (%zu wheel states lost so far)",
              core::name(side), static_cast<unsigned long long>(sequence.gap_from()),
              static_cast<unsigned long long>(sequence.gap_to()), lost);
  } else {
    log::warn(
        "the %s wheel's first recorded state is seq %llu: the earlier ones are lost (this "
        "recorder started late, or again; %zu wheel states lost so far)",
        core::name(side), static_cast<unsigned long long>(sequence.first().value_or(0)), lost);
  }
}

void RecorderNode::open_file() {
  for (const std::string& stale : files::remove_derived_files(params_.out_dir)) {
    log::info("removed %s: it described the recording this one replaces", stale.c_str());
  }
  const std::filesystem::path dir(params_.out_dir);
  // What a reader needs first, on disk before any sample: the config, and a
  // summary naming the run (so that a restarted recorder knows its folder).
  files::write_whole_file((dir / files::kConfigFile).string(), params_.effective_config);
  files::write_whole_file((dir / files::kSummaryFile).string(),
                  "# ddsbot recorder: recording in progress\nrun_id: \"" + params_.run_id + "\"\n");
  const std::string path = mcap_path();
  const std::string part = path + ".part";
  sink_ = std::make_unique<FileSink>(part);
  writer_ = std::make_unique<mcap::Writer>(*sink_, mcap::WriterOptions{});
  std::map<std::string, std::uint16_t> schemas;  // one per type, shared by its topics
  for (const RecordedTopic& stream : tap_->topics()) {
    auto [it, added] = schemas.emplace(stream.type_name, 0);
    if (added) {
      const std::string_view idl = schema_of(stream.type_name);
      it->second = writer_->add_schema(stream.type_name, kSchemaEncoding,
                                       mcap::Bytes(idl.begin(), idl.end()));
    }
    writer_->add_channel(it->second, stream.topic, kMessageEncoding);
  }
  const RecorderSettings& s = params_.settings;
  writer_->add_metadata({kRunMetadata,
                         {{"run_id", params_.run_id},
                          {"mode", params_.mode},
                          {"version", DDSBOT_VERSION}}});
  writer_->add_metadata({kConfigMetadata, {{"yaml", params_.effective_config}}});
  writer_->add_metadata(
      {kSettingsMetadata,
       {{"period_ns", std::to_string(s.period_ns)},
        {"wheel_radius_m", number(s.references.kinematics.wheel_radius_m())},
        {"wheel_base_m", number(s.references.kinematics.wheel_base_m())},
        {"setpoint_source", std::to_string(static_cast<int>(s.references.source))},
        {"setpoint_timeout_s", number(s.references.timeout_s)},
        {"from_the_first_tick", s.from_the_first_tick ? "true" : "false"}}});
  // A restarted recorder of this run: what its predecessor recorded comes first.
  if (std::filesystem::exists(path)) {
    const std::size_t copied = copy_messages(path, *writer_);
    log::info("continuing %s: %zu samples of the earlier recorder kept", path.c_str(), copied);
  }
  std::filesystem::rename(part, path);  // the open file keeps its descriptor
  for (mcap::Message& m : pending_) writer_->write(m);
  pending_.clear();
  if (pending_dropped_ > 0) {
    log::warn("%zu samples before the first wheel state were not kept", pending_dropped_);
  }
}

void RecorderNode::store(std::uint16_t channel, std::uint32_t sequence, std::int64_t stamp_ns,
                         std::vector<std::uint8_t> bytes, Clock::time_point now) {
  mcap::Message m{channel, sequence,
                  static_cast<std::uint64_t>(now.time_since_epoch().count() + wall_offset_ns_),
                  static_cast<std::uint64_t>(stamp_ns < 0 ? 0 : stamp_ns), std::move(bytes)};
  ++samples_;
  if (writer_) {
    writer_->write(m);
  } else if (!closed_) {
    if (pending_.size() < kMaxPendingSamples) {
      pending_.push_back(std::move(m));
    } else {
      ++pending_dropped_;
    }
  }
}

Verdict RecorderNode::react(Clock::time_point now) {
  drain(now);
  publish_progress(false);
  if (params_.lossless && sequences_.states_lost() > 0) {
    return Verdict::failed("lossless recording: " + std::to_string(sequences_.states_lost()) +
                           " wheel states lost (--lossless)");
  }
  return Verdict::carry_on();
}

std::optional<Node::Clock::time_point> RecorderNode::deadline() const {
  if (!writer_) return std::nullopt;
  return Clock::now() + std::chrono::milliseconds(250);
}

std::size_t RecorderNode::drain(Clock::time_point now) {
  std::size_t n = 0;
  n += tap_->drain([&](const TappedSample& sample) {
    const RecordedTopic& topic = tap_->topics()[sample.topic];
    for (Side side : core::kSides) {
      if (topic.topic == wheel_state(side)) on_state(side, sample.seq, sample.writer);
    }
    streams_[sample.topic]->last_seq = sample.seq;
    // The channel ids are the tap's topic indexes (open_file adds them in order).
    store(static_cast<std::uint16_t>(sample.topic), static_cast<std::uint32_t>(sample.seq),
          sample.stamp_ns, *sample.cdr, now);
  });
  if (writer_) {
    const auto wall = static_cast<std::uint64_t>(now.time_since_epoch().count() + wall_offset_ns_);
    writer_->close_chunk_if_older(wall);
  }
  if (n > 0) io_.mark_active();
  return n;
}

void RecorderNode::publish_progress(bool always) {
  const std::optional<std::uint64_t> through = sequences_.recorded_through();
  if (!through) return;
  if (!always && progress_sent_ && *through < *progress_sent_ + kProgressEveryTicks) return;
  if (progress_sent_ && *through == *progress_sent_) return;
  msg::RecorderProgress progress;
  progress.header().seq(progress_count_++);
  progress.recorded_through(*through);
  progress_.write(progress);
  progress_sent_ = through;
}

void RecorderNode::finish() {
  if (closed_) return;
  drain(Clock::now());
  close_file();
}

bool RecorderNode::per_tick_streams_complete() const {
  const std::optional<std::uint64_t> through = sequences_.recorded_through();
  if (!through) return true;
  for (const auto& stream : streams_) {
    if (stream->per_tick && stream->last_seq && *stream->last_seq < *through) return false;
  }
  return true;
}

void RecorderNode::linger() {
  // The run's last samples are still on their way when it ends: odometry
  // sends its last estimates (in lockstep, a batch of up to 64) as it
  // finishes, with the clock. Every stream that answers ticks (commands,
  // odometry, ground truth) and has spoken must reach the last tick, and
  // the topics be quiet for a while; all bounded by kLingerMax.
  const auto until = Clock::now() + kLingerMax;
  auto quiet_since = Clock::now();
  while (Clock::now() < until) {
    if (drain(Clock::now()) > 0) quiet_since = Clock::now();
    if (per_tick_streams_complete() && Clock::now() - quiet_since >= kLingerQuiet) return;
    std::this_thread::sleep_for(kLingerPoll);
  }
  if (!per_tick_streams_complete()) {
    log::warn("closing the recording without the last samples of every topic (waited %lld ms)",
              static_cast<long long>(
                  std::chrono::duration_cast<std::chrono::milliseconds>(kLingerMax).count()));
  }
}

void RecorderNode::shutdown() {
  if (closed_) return;
  try {
    if (writer_) linger();
    drain(Clock::now());
    close_file();
  } catch (const std::exception& e) {
    // Shutdown must not throw; every chunk closed so far is on disk.
    log::error("recording not closed: %s", e.what());
  }
}

void RecorderNode::close_file() {
  closed_ = true;
  if (!writer_) {
    // A run that failed before its first sample must not replace a recording.
    log::warn("no wheel state came: nothing written to %s", params_.out_dir.c_str());
    return;
  }
  writer_->close();
  log::info("wrote %s: %llu samples of %zu topics, %zu wheel states lost", mcap_path().c_str(),
            static_cast<unsigned long long>(writer_->statistics().message_count), streams_.size(),
            sequences_.states_lost());
}

// A status sample goes out whenever this text changes, and the recorder
// records the status topic too: so it changes every thousand ticks, not with
// each sample, or the recorder's own status would keep it busy.
std::string RecorderNode::status_detail() const {
  const std::size_t states = sequences_.wheel(Side::left).received();
  return "recorded " + std::to_string(states / 1000 * 1000) + "+ ticks, " +
         std::to_string(sequences_.states_lost()) + " wheel states lost";
}

std::vector<std::string> RecorderNode::report() const {
  std::vector<std::string> lines{"recorded " + std::to_string(samples_) + " samples, " +
                                 std::to_string(sequences_.states_lost()) + " wheel states lost"};
  if (sequences_.duplicates() > 0) {
    lines.push_back(std::to_string(sequences_.duplicates()) + " duplicate state(s) dropped (re-sends)");
  }
  if (sequences_.writer_restarts() > 0) {
    lines.push_back(std::to_string(sequences_.writer_restarts()) + " restart(s) of the states' writer");
  }
  return lines;
}

}  // namespace ddsbot::recorder
