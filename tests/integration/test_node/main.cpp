// ddsbot-test-node: a service that misbehaves on purpose, so that tests can
// check what the lifecycle and the launcher make of it.
//   --fail-at construct   throws while its node is being built
//   --fail-at react       throws in a reaction half a second after it started
//                         (by then the launcher hears its FAILED status)
//   --fail-at sample      throws on the first left wheel state it takes half a
//                         second after it started: in Fast DDS's receive
//                         thread, where a sample's reaction runs
//   --fail-at deadline    on its first left wheel state, sets itself a deadline
//                         50 ms later, and fails when woken for it, saying how
//                         late it was: a deadline that a reaction in the
//                         receive thread set must wake the service's thread
//   --never-ready         never becomes ready
//   --react-interval-ms N a batched node taking the left wheel states, woken
//                         by them at most every N ms (Node::react_interval);
//                         its trace has a row per reaction that took any:
//                         when (steady clock, ns), and how many
#include <optional>
#include <stdexcept>
#include <string>

#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/service_main.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/WheelPubSubTypes.h"

namespace {

class TestNode final : public ddsbot::Node {
 public:
  TestNode(std::string fail_at, bool never_ready, int react_interval_ms, ddsbot::NodeIo& io)
      : fail_at_(std::move(fail_at)),
        never_ready_(never_ready),
        react_interval_(std::chrono::milliseconds(react_interval_ms)) {
    if (fail_at_ == "construct") throw std::runtime_error("test node: thrown in construction");
    if (fail_at_ == "sample" || fail_at_ == "deadline") {
      states_ = io.reader<ddsbot::msg::WheelStatePubSubType>(
          ddsbot::topics::wheel_state(ddsbot::core::Side::left));
    }
    if (paced()) {
      // Best effort, as the bridge reads: the plant keeps no acknowledgements for it.
      states_ = io.reader<ddsbot::msg::WheelStatePubSubType>(
          ddsbot::topics::wheel_state(ddsbot::core::Side::left), ddsbot::dds::Channel::latest);
      trace_ = io.trace("react_ns,states");
    }
  }
  bool ready() override { return !never_ready_; }
  Wake wake() const override { return paced() ? Wake::batched : Wake::on_arrival; }
  Clock::duration react_interval() const override { return react_interval_; }
  ddsbot::Verdict start(Clock::time_point now) override {
    started_ = now;
    return ddsbot::Verdict::carry_on();
  }
  ddsbot::Verdict react(Clock::time_point now) override {
    const bool late = now - started_ >= std::chrono::milliseconds(500);
    if (fail_at_ == "react" && late) throw std::runtime_error("test node: thrown in react");
    ddsbot::msg::WheelState state;
    int taken = 0;
    while (states_.take(state)) {
      if (fail_at_ == "sample" && late) throw std::runtime_error("test node: thrown on a sample");
      if (fail_at_ == "deadline" && !first_sample_) first_sample_ = now;
      ++taken;
    }
    if (paced() && taken > 0) {
      trace_.row({static_cast<double>(now.time_since_epoch().count()), static_cast<double>(taken)});
    }
    if (first_sample_ && now >= *first_sample_ + kDeadlineAfterSample) {
      const auto late_ms =
          std::chrono::duration_cast<std::chrono::milliseconds>(now - *first_sample_).count();
      return ddsbot::Verdict::failed("test node: woken for its deadline " +
                                     std::to_string(late_ms) + " ms after the sample");
    }
    return ddsbot::Verdict::carry_on();
  }
  // Woken soon after start, so that a reaction happens without any input;
  // failing on a sample, only by input.
  std::optional<Clock::time_point> deadline() const override {
    if (fail_at_ == "sample" || paced()) return std::nullopt;
    if (fail_at_ == "deadline") {
      if (!first_sample_) return std::nullopt;
      return *first_sample_ + kDeadlineAfterSample;
    }
    return Clock::now() + std::chrono::milliseconds(10);
  }

 private:
  bool paced() const { return react_interval_ > Clock::duration::zero(); }

  std::string fail_at_;
  bool never_ready_;
  Clock::duration react_interval_;
  ddsbot::CsvTrace trace_;
  Clock::time_point started_;
  ddsbot::Input<ddsbot::msg::WheelStatePubSubType> states_;
  static constexpr std::chrono::milliseconds kDeadlineAfterSample{50};
  std::optional<Clock::time_point> first_sample_;
};

}  // namespace

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-test-node: a service that misbehaves on purpose", "test");
  std::string fail_at;
  bool never_ready = false;
  service.cli()
      .add_option("--fail-at", fail_at, "construct | react | sample | deadline")
      ->check(CLI::IsMember({"construct", "react", "sample", "deadline"}));
  service.cli().add_flag("--never-ready", never_ready, "never become ready");
  int react_interval_ms = 0;
  service.cli()
      .add_option("--react-interval-ms", react_interval_ms,
                  "take the left wheel states, woken by them at most this often")
      ->check(CLI::Range(0, 1000));
  return service.run(argc, argv, [&](const ddsbot::config::Config&, ddsbot::NodeIo& io) {
    return std::make_unique<TestNode>(fail_at, never_ready, react_interval_ms, io);
  });
}
