#include "recording_export.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"
#include "file_sink.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "ddsbot_node/recorded_topics.hpp"

namespace ddsbot::recorder {

using namespace topics;  // the recorded topics, their schemas and the metadata names

using core::Side;
namespace fs = std::filesystem;

namespace {

template <class PubSub>
typename PubSub::type decode(const mcap::Message& m, const std::string& topic) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  typename PubSub::type out;
  bool ok = false;
  try {
    ok = type.deserialize(&payload, &out);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) {
    throw std::runtime_error("a message on " + topic + " (sequence " + std::to_string(m.sequence) +
                             ") is not a " + type.getName());
  }
  return out;
}

double number(const mcap::StringMap& map, const char* key) {
  const auto it = map.find(key);
  if (it == map.end()) throw std::runtime_error(std::string("its recorder metadata has no ") + key);
  return std::strtod(it->second.c_str(), nullptr);
}

// Feeds a recording's messages to a RunRecorder, as the live recorder got them.
class TableBuilder final : public mcap::Visitor {
 public:
  void on_channel(const mcap::Channel& c) override { topics_[c.id] = c.topic; }
  void on_metadata(const mcap::Metadata& m) override {
    if (m.name == kRunMetadata) {
      if (auto it = m.entries.find("run_id"); it != m.entries.end()) run_id = it->second;
    } else if (m.name == kConfigMetadata) {
      if (auto it = m.entries.find("yaml"); it != m.entries.end()) config_yaml = it->second;
    } else if (m.name == kSettingsMetadata && !recorder) {
      RecorderSettings s{{core::DiffDriveKinematics(number(m.entries, "wheel_radius_m"),
                                                    number(m.entries, "wheel_base_m")),
                          static_cast<core::ReferenceSource>(
                              static_cast<int>(number(m.entries, "setpoint_source"))),
                          number(m.entries, "setpoint_timeout_s")},
                         static_cast<std::int64_t>(number(m.entries, "period_ns")),
                         m.entries.count("from_the_first_tick") > 0 &&
                             m.entries.at("from_the_first_tick") == "true"};
      recorder.emplace(s);
    }
  }
  void on_message(const mcap::Message& m) override {
    const auto it = topics_.find(m.channel_id);
    if (it == topics_.end()) throw std::runtime_error("a message on a channel never announced");
    if (!recorder) throw std::runtime_error("no ddsbot recorder metadata before its first message");
    const std::string& topic = it->second;
    for (Side side : core::kSides) {
      if (topic == topics::wheel_state(side)) {
        const auto s = decode<msg::WheelStatePubSubType>(m, topic);
        recorder->on_state(side, {s.header().seq(), s.header().stamp_ns(), s.counts(),
                                  s.position_rad(), s.velocity_rad_s(), s.applied_voltage_v()});
        return;
      }
      if (topic == topics::wheel_command(side)) {
        const auto c = decode<msg::WheelCommandPubSubType>(m, topic);
        recorder->on_command(side, c.header().stamp_ns(), c.voltage_v());
        return;
      }
      if (topic == topics::wheel_setpoint(side)) {
        const auto s = decode<msg::WheelSetpointPubSubType>(m, topic);
        if (s.open_loop()) {
          recorder->on_wheel_voltage(side, s.header().stamp_ns(), s.voltage_v());
        } else {
          recorder->on_wheel_setpoint(side, s.header().stamp_ns(), s.velocity_rad_s());
        }
        return;
      }
    }
    if (topic == topics::kBodyCommand) {
      const auto b = decode<msg::BodyCommandPubSubType>(m, topic);
      recorder->on_body_command(b.header().stamp_ns(), convert::to_core(b));
    } else if (topic == topics::kOdometry) {
      const auto o = decode<msg::OdometryEstimatePubSubType>(m, topic);
      recorder->on_odometry(o.header().stamp_ns(), convert::to_core(o));
    } else if (topic == topics::kGroundTruth) {
      const auto t = decode<msg::Pose2DPubSubType>(m, topic);
      recorder->on_truth(t.header().stamp_ns(), convert::to_core(t));
    } else if (topic == topics::kLinkHealth) {
      recorder->on_board_resets(decode<msg::LinkHealthPubSubType>(m, topic).board_resets());
    }
  }

  std::optional<RunRecorder> recorder;
  std::string run_id, config_yaml;

 private:
  std::map<std::uint16_t, std::string> topics_;
};

std::string summary_yaml(const RecorderCounts& c, const std::string& run_id) {
  std::string out = "# ddsbot recorder: what recording.tsv and recording.mat hold\n";
  const auto add = [&](const char* key, std::size_t value, const char* comment) {
    out += std::string(key) + ": " + std::to_string(value) + "   # " + comment + "\n";
  };
  out += "run_id: \"" + run_id + "\"\n";
  add("rows", c.rows, "samples, from the first wheel state to the last");
  add("states_lost", c.states_lost, "wheel states that never came (both wheels)");
  add("duplicates", c.duplicates, "states seen again (lockstep re-sends), dropped");
  add("writer_restarts", c.writer_restarts, "a new writer of the states numbering lower");
  add("board_resets", c.board_resets, "the board restarted (the gateway's count)");
  add("rows_without_command", c.rows_without_command, "a wheel's command never came");
  add("first_seq", c.first_seq.value_or(0), "the first state recorded");
  return out;
}

}  // namespace

ExportedRun export_recording(const std::string& mcap_path) {
  TableBuilder builder;
  ExportedRun run;
  try {
    run.read = mcap::read_file(mcap_path, builder, mcap::ReadOptions{true});
  } catch (const mcap::FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw mcap::FormatError(mcap_path, 0, e.what());
  }
  if (!builder.recorder) {
    if (!run.read.cut.empty()) {
      throw mcap::FormatError(mcap_path, run.read.whole_bytes,
                              run.read.cut + ", before any of a ddsbot recording's records");
    }
    throw mcap::FormatError(mcap_path, 0, "not a ddsbot recording (no ddsbot.recorder metadata)");
  }
  run.table = builder.recorder->table();
  run.counts = builder.recorder->counts();
  run.run_id = builder.run_id;
  run.config_yaml = builder.config_yaml;
  return run;
}

void write_export(const ExportedRun& run, const ExportFiles& files) {
  if (!files.tsv.empty()) recording::write_tsv(run.table, files.tsv);
  if (!files.mat.empty()) recording::write_mat(run.table, files.mat);
  if (!files.summary.empty()) recording::write_whole_file(files.summary, summary_yaml(run.counts, run.run_id));
}

ExportedRun export_beside(const std::string& mcap_path) {
  const ExportedRun run = export_recording(mcap_path);
  const fs::path dir = fs::path(mcap_path).parent_path();
  write_export(run, {(dir / recording::kTsvFile).string(), (dir / recording::kMatFile).string(),
                     (dir / recording::kSummaryFile).string()});
  return run;
}

namespace {

class Copier final : public mcap::Visitor {
 public:
  explicit Copier(mcap::Writer& writer) : writer_(writer) {
    const auto topics = recorded_topics();
    for (std::size_t i = 0; i < topics.size(); ++i) {
      ids_[topics[i].topic] = static_cast<std::uint16_t>(i);
    }
  }
  void on_channel(const mcap::Channel& c) override {
    const auto it = ids_.find(c.topic);
    if (it != ids_.end()) map_[c.id] = it->second;
  }
  void on_message(const mcap::Message& m) override {
    const auto it = map_.find(m.channel_id);
    if (it == map_.end()) return;
    mcap::Message copy = m;
    copy.channel_id = it->second;
    writer_.write(copy);
    ++copied;
  }
  std::size_t copied = 0;

 private:
  mcap::Writer& writer_;
  std::map<std::string, std::uint16_t> ids_;
  std::map<std::uint16_t, std::uint16_t> map_;
};

// Every record as it was, into a new file with its summary.
class Rewriter final : public mcap::Visitor {
 public:
  explicit Rewriter(mcap::Writer& writer) : writer_(writer) {}
  void on_schema(const mcap::Schema& s) override {
    schemas_[s.id] = writer_.add_schema(s.name, s.encoding, s.data);
  }
  void on_channel(const mcap::Channel& c) override {
    const auto schema = schemas_.find(c.schema_id);
    channels_[c.id] = writer_.add_channel(schema == schemas_.end() ? 0 : schema->second, c.topic,
                                          c.message_encoding, c.metadata);
  }
  void on_message(const mcap::Message& m) override {
    const auto it = channels_.find(m.channel_id);
    if (it == channels_.end()) return;
    mcap::Message copy = m;
    copy.channel_id = it->second;
    writer_.write(copy);
  }
  void on_metadata(const mcap::Metadata& m) override { writer_.add_metadata(m); }

 private:
  mcap::Writer& writer_;
  std::map<std::uint16_t, std::uint16_t> schemas_, channels_;
};

}  // namespace

std::size_t copy_messages(const std::string& mcap_path, mcap::Writer& writer) {
  Copier copier(writer);
  mcap::read_file(mcap_path, copier, mcap::ReadOptions{true});
  return copier.copied;
}

mcap::ReadReport recover(const std::string& mcap_path, const std::string& out) {
  const std::string tmp = out + ".recovering";
  mcap::ReadReport report;
  {
    FileSink sink(tmp);
    mcap::Writer writer(sink, mcap::WriterOptions{});
    Rewriter rewriter(writer);
    try {
      report = mcap::read_file(mcap_path, rewriter, mcap::ReadOptions{true});
    } catch (...) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw;
    }
    writer.close();
  }
  fs::rename(tmp, out);
  return report;
}

}  // namespace ddsbot::recorder
