// The recorder service: every sample of every topic of the run, streamed as
// it comes into DIR/recording.mcap (the samples' CDR bytes, each topic a
// channel with its IDL schema, chunked and compressed), so that memory stays
// flat and a crash loses at most the open chunk. DIR/config.yaml (the
// effective config) is written when the first wheel state comes. The TSV and
// MAT tables are derived from the MCAP afterwards (recording_export.hpp).
// It reads topics only, never another service's traces. It writes nothing
// where no wheel state came, and refuses a folder that holds another run's
// recording unless told to replace it.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_mcap/writer.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/path_claim.hpp"
#include "ddsbot_node/topic_tap.hpp"
#include "file_sink.hpp"
#include "msg/RecorderPubSubTypes.h"
#include "run_recorder.hpp"

namespace ddsbot::recorder {

struct RecorderParams {
  std::string out_dir;
  RecorderSettings settings;
  std::string effective_config;  // YAML
  std::string run_id;            // "" outside a launched run
  bool force = false;            // replace another run's recording in out_dir
  bool lossless = false;         // a lost sample fails the run
  std::string mode;              // simulated | hardware, for the recording's metadata
  // Part of a lockstep graph: the per-tick topics come from its other
  // services' batches (SampleBatcher), this many, not sample by sample.
  std::optional<int> batch_writers;
};

// Progress goes out every this many ticks: a lockstep clock lets the
// recorder fall kRecorderWindowTicks behind (plant_node), well within it.
inline constexpr std::uint64_t kProgressEveryTicks = 16;
// Samples held until the first wheel state opens the file (a run that never
// gets one writes nothing): a few ticks' worth of every other topic.
inline constexpr std::size_t kMaxPendingSamples = 4096;
// At the run's end: samples taken until every per-tick topic has reached the
// last tick and the topics are quiet this long, for at most kLingerMax
// (inside the launcher's stop timeout), looking every kLingerPoll.
inline constexpr auto kLingerQuiet = std::chrono::milliseconds(100);
inline constexpr auto kLingerMax = std::chrono::milliseconds(1200);
inline constexpr auto kLingerPoll = std::chrono::milliseconds(10);

class RecorderNode final : public Node {
 public:
  RecorderNode(RecorderParams params, NodeIo& io);
  ~RecorderNode() override;

  Verdict react(Clock::time_point now) override;
  // Many topics, none of whose writers waits for it: batched, off the receive thread.
  Wake wake() const override { return Wake::batched; }
  // A quiet stream still closes its chunk within the chunk's span.
  std::optional<Clock::time_point> deadline() const override;
  void finish() override;
  void shutdown() override;
  std::string status_detail() const override;
  std::vector<std::string> report() const override;

  // Where the recording goes (DIR/recording.mcap).
  std::string mcap_path() const;

 private:
  struct Stream;
  void claim_folder();
  std::size_t drain(Clock::time_point now);  // the samples taken
  void linger();
  bool per_tick_streams_complete() const;
  void store(std::uint16_t channel, std::uint32_t sequence, std::int64_t stamp_ns,
             std::vector<std::uint8_t> bytes, Clock::time_point now);
  void open_file();
  void on_state(core::Side side, std::uint64_t seq, std::uint64_t writer);
  void publish_progress(bool always);
  void close_file();

  RecorderParams params_;
  std::unique_ptr<PathClaim> claim_;  // the folder, held while recording
  NodeIo& io_;
  StateSequences sequences_;
  std::unique_ptr<TopicTap> tap_;
  std::vector<std::unique_ptr<Stream>> streams_;  // what each tapped topic tells
  std::unique_ptr<FileSink> sink_;
  std::unique_ptr<mcap::Writer> writer_;
  std::deque<mcap::Message> pending_;  // until the first wheel state
  std::size_t pending_dropped_ = 0;
  bool has_state_ = false;
  std::uint64_t samples_ = 0;
  std::int64_t wall_offset_ns_ = 0;  // steady -> wall clock, for MCAP's log times
  Output<msg::RecorderProgressPubSubType> progress_;
  std::optional<std::uint64_t> progress_sent_;
  std::uint64_t progress_count_ = 0;
  log::Throttle loss_log_;
  std::size_t lost_said_ = 0;
  bool closed_ = false;
};

}  // namespace ddsbot::recorder
