// What a node gets to wire itself up: readers (a sample runs its reaction, see
// Reactor), writers (whose failures are logged, throttled), its trace, and its
// place in the run. The topics it asks for are its declared inputs and
// outputs, logged at READY.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/ports.hpp"
#include "ddsbot_node/recorded_topics.hpp"
#include "ddsbot_node/sample_batcher.hpp"
#include "ddsbot_node/reactor.hpp"
#include "ddsbot_node/test_bus.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"

namespace ddsbot {

// This service's place in the run, from the launcher's command line.
struct ServiceContext {
  std::string name;
  std::string run_id;     // "" outside a launched run (the default partition)
  bool in_graph = false;  // the config lists this service in its mode
  int restart = 0;        // 0 for the first start, then 1, 2, ...
  std::string trace_dir;  // "" for no trace
  bool clock = false;     // its end is the run's end
  double duration_s = 0;  // the run's length (run.duration_s); 0: until stopped
  double ready_timeout_s = 0;  // --ready-timeout: not READY by then fails; 0: no limit
  // --launch-changes: how many `launch --set` changes the launcher wrote
  // before the run. A node that applies them is READY only once it has them.
  int launch_changes = 0;
  // --print-io: the node is built to say its topics, never run; a node that
  // would touch hardware (a port, a simulated board) leaves it alone.
  bool describe_only = false;
};

// When a reader must have matched a writer. Before READY: it needs every
// sample from the first tick. The clock starts once every service is READY,
// and a writer keeps only its last dds::kStreamDepth samples for a late
// joiner: at 50 times real time and a 10 ms period that is 100 x 10 ms / 50 =
// 20 ms of run, less than endpoint matching may take on a busy machine.
enum class Match { any_time, before_ready };

// What a node wires itself to: a participant's topics in a service, or a
// TestBus in a unit test (the node cannot tell the difference).
class NodeIo {
 public:
  NodeIo(dds::Participant& participant, dds::Waiter& waiter, Reactor& reactor,
         ServiceContext context)
      : participant_(&participant),
        waiter_(&waiter),
        reactor_(&reactor),
        context_(std::move(context)) {}
  // For unit tests: every reader and writer is one of the bus's topics.
  NodeIo(TestBus& bus, ServiceContext context) : bus_(&bus), context_(std::move(context)) {}

  // Channel::latest for a reader on the control path (see dds::Channel).
  template <typename PubSubType>
  // `writers`: how many writers a Match::before_ready reader waits for.
  Input<PubSubType> reader(const std::string& topic, dds::Channel channel = dds::Channel::stream,
                           Match match = Match::any_time, int writers = 1) {
    reads_.push_back(topic);
    if (bus_ != nullptr) return Input<PubSubType>(bus_->topic<typename PubSubType::type>(topic));
    auto reader = participant_->make_reader<PubSubType>(topic, channel);
    reactor_->listen(*reader.entity());
    if (match == Match::before_ready) must_match_.push_back({topic, reader.entity(), writers});
    return Input<PubSubType>(reader);
  }
  // A reader of a topic only the services named in `writers` may write in
  // this run (dds::Participant::make_guarded_reader). Outside a launched run
  // there is no graph to name them, and it is a plain reader.
  template <typename PubSubType>
  Input<PubSubType> guarded_reader(const std::string& topic, std::set<std::string> writers,
                                   dds::Channel channel = dds::Channel::stream) {
    if (bus_ != nullptr || context_.run_id.empty()) return reader<PubSubType>(topic, channel);
    reads_.push_back(topic);
    auto reader = participant_->make_guarded_reader<PubSubType>(topic, channel, std::move(writers));
    reactor_->listen(*reader.entity());
    return Input<PubSubType>(reader);
  }
  // The topics of Match::before_ready readers that have not matched their
  // writers yet ("topic (2 of 4 writers)" when waiting for more than one).
  std::vector<std::string> unmatched() const;

  // `delivery`: Delivery::batches_only keeps the samples from the topic's
  // readers (a TestBus still sees them written).
  template <typename PubSubType>
  Output<PubSubType> writer(const std::string& topic, dds::Writers writers = dds::Writers::shared,
                            dds::Channel channel = dds::Channel::stream,
                            Delivery delivery = Delivery::readers) {
    writes_.push_back(topic);
    if (bus_ != nullptr) {
      return Output<PubSubType>(bus_->topic<typename PubSubType::type>(topic), topic, &active_);
    }
    const bool batched = topics::batched_in_lockstep(topic);
    return Output<PubSubType>(participant_->make_writer<PubSubType>(topic, channel, writers), topic,
                              &active_, batched ? batcher_ : nullptr, delivery,
                              batched ? live_batcher_ : nullptr, live_rate_hz_);
  }

  // From now on, the writers made for the per-tick topics repeat their
  // samples on ddsbot/recorder/batch (SampleBatcher): a lockstep service's,
  // so that recording it is cheap. On a TestBus (unit tests, --print-io)
  // the topic is only declared.
  void batch_for_recorder();
  // The same on ddsbot/live/batch for the graph's Foxglove bridge, but of
  // each writer at most `rate_hz` samples a second (wall clock, as the
  // bridge's bridge.max_rate_hz; 0: every one), each batch at most
  // SampleBatcher::kLiveMaxAge old.
  void batch_for_live_view(double rate_hz);
  // The batchers, if batch_for_recorder() or batch_for_live_view() made
  // them; batchers(): both, null where there is none, for the lifecycle to
  // flush.
  SampleBatcher* batcher() const { return batcher_.get(); }
  SampleBatcher* live_batcher() const { return live_batcher_.get(); }
  std::array<SampleBatcher*, 2> batchers() const { return {batcher_.get(), live_batcher_.get()}; }
  // Whether batch_for_recorder() was called: the graph's services batch
  // (also on a TestBus, where there is no batcher).
  bool graph_batches() const { return graph_batches_; }
  // Whether batch_for_live_view() was called.
  bool live_batches() const { return live_batches_; }

  // A condition the node triggers from its own threads to be woken (in a
  // unit test the test wakes it, by calling react()).
  void wake_on(eprosima::fastdds::dds::Condition& condition) {
    if (waiter_ != nullptr) waiter_->attach(condition);
  }

  // This service's CSV trace, or a disabled one; a restart appends to it.
  CsvTrace trace(const std::string& header) const {
    const std::string path = trace_path(context_.trace_dir, context_.name);
    if (path.empty()) return CsvTrace();
    return CsvTrace(path, header,
                    context_.restart > 0 ? CsvTrace::Mode::append : CsvTrace::Mode::truncate);
  }

  const ServiceContext& context() const { return context_; }
  const std::vector<std::string>& reads() const { return reads_; }
  const std::vector<std::string>& writes() const { return writes_; }
  bool active() const { return active_; }  // has written anything yet
  // A sink that writes nothing is RUNNING once it processes its first sample.
  void mark_active() { active_ = true; }

 private:
  // A batch topic's writer and its batcher (none on a TestBus), the topic declared.
  std::shared_ptr<SampleBatcher> batch_writer(const char* topic,
                                              SampleBatcher::Clock::duration max_age);

  dds::Participant* participant_ = nullptr;
  dds::Waiter* waiter_ = nullptr;
  Reactor* reactor_ = nullptr;
  TestBus* bus_ = nullptr;
  ServiceContext context_;
  std::vector<std::string> reads_;
  std::vector<std::string> writes_;
  struct MustMatch {
    std::string topic;
    eprosima::fastdds::dds::DataReader* reader;
    int writers;
  };
  std::vector<MustMatch> must_match_;
  bool active_ = false;
  std::shared_ptr<SampleBatcher> batcher_;
  bool graph_batches_ = false;
  std::shared_ptr<SampleBatcher> live_batcher_;
  double live_rate_hz_ = 0.0;
  bool live_batches_ = false;
};

}  // namespace ddsbot
