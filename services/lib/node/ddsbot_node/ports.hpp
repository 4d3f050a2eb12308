// A node's reader and writer handles, whatever carries their samples: a
// participant's DDS entities in a service, or a TestBus in a unit test.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "ddsbot_dds/reader.hpp"
#include "ddsbot_dds/writer.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/sample_batcher.hpp"
#include "ddsbot_node/test_bus.hpp"

namespace ddsbot {

template <typename PubSubType>
class Input {
 public:
  using Sample = typename PubSubType::type;
  Input() = default;
  explicit Input(dds::Reader<PubSubType> reader) : reader_(reader) {}
  explicit Input(std::shared_ptr<TestTopic<Sample>> test) : test_(std::move(test)) {}

  // The next sample; false when none is left. If asked, also when its writer
  // wrote it (wall clock, ns) and which writer it was (differs between writers).
  bool take(Sample& sample, std::int64_t* written_ns = nullptr, std::uint64_t* writer = nullptr) {
    if (!test_) return reader_.take(sample, written_ns, writer);
    if (test_->inbox.empty()) return false;
    const auto& fed = test_->inbox.front();
    sample = fed.sample;
    if (written_ns != nullptr) *written_ns = fed.written_ns;
    if (writer != nullptr) *writer = fed.writer;
    test_->inbox.pop_front();
    return true;
  }

 private:
  dds::Reader<PubSubType> reader_;
  std::shared_ptr<TestTopic<Sample>> test_;
};

// Where an Output's samples go: to the topic's readers (and the recorder's
// batches, in a graph that batches), or only to the batches. The latter is
// for samples the graph's readers get another way (the scenario's
// references in lockstep, see Scenario.idl) but a recording still has on
// their own topics.
enum class Delivery { readers, batches_only };

// A writer that counts as the node's output: its first successful write makes
// the service RUNNING, and a refused sample is logged, at most once a second.
template <typename PubSubType>
class Output {
 public:
  using Sample = typename PubSubType::type;
  Output() = default;
  // `batch`, if given, repeats every sample written into the recorder's
  // batches (SampleBatcher); `live`, at most `live_rate_hz` of them a
  // second (0: all), into the bridge's.
  Output(dds::Writer<PubSubType> writer, std::string topic, bool* active,
         std::shared_ptr<SampleBatcher> batch = nullptr, Delivery delivery = Delivery::readers,
         std::shared_ptr<SampleBatcher> live = nullptr, double live_rate_hz = 0.0)
      : writer_(writer),
        topic_(std::move(topic)),
        active_(active),
        batch_(std::move(batch)),
        live_(std::move(live), live_rate_hz),
        writer_id_(batch_ || live_.batcher ? writer_.id() : 0),
        to_readers_(delivery == Delivery::readers) {}
  Output(std::shared_ptr<TestTopic<Sample>> test, std::string topic, bool* active)
      : test_(std::move(test)), topic_(std::move(topic)), active_(active) {}

  bool write(Sample& sample) {
    if (test_ || !to_readers_ || writer_.write(sample)) {
      if (test_) test_->written.push_back(sample);
      if (batch_ || live_.batcher) {
        // One reading of each clock for both batchers, on every tick.
        const std::int64_t written_ns = wall_ns();
        const SampleBatcher::Clock::time_point now = SampleBatcher::Clock::now();
        if (batch_) batch_->add<PubSubType>(topic_, writer_id_, sample, written_ns, now);
        if (live_.batcher) live_.add<PubSubType>(topic_, writer_id_, sample, written_ns, now);
      }
      if (active_ != nullptr) *active_ = true;
      return true;
    }
    if (throttle_.allow()) {
      log::warn("DDS refused a sample on %s (%llu more not logged)", topic_.c_str(),
                static_cast<unsigned long long>(throttle_.suppressed()));
    }
    return false;
  }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return test_ != nullptr || writer_.wait_for_acknowledgments(timeout);
  }

 private:
  dds::Writer<PubSubType> writer_;
  std::shared_ptr<TestTopic<Sample>> test_;
  static std::int64_t wall_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  std::string topic_;
  bool* active_ = nullptr;
  std::shared_ptr<SampleBatcher> batch_;
  ThinnedBatcher live_;
  std::uint64_t writer_id_ = 0;
  bool to_readers_ = true;
  log::Throttle throttle_;
};

}  // namespace ddsbot
