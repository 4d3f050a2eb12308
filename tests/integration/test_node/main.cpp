// ddsbot-test-node: a service that misbehaves on purpose, so that tests can
// check what the lifecycle and the launcher make of it.
//   --fail-at construct   throws while its node is being built
//   --fail-at react       throws in a reaction half a second after it started
//                         (by then the launcher hears its FAILED status)
//   --never-ready         never becomes ready
#include <stdexcept>

#include "ddsbot_common/service_main.hpp"

namespace {

class TestNode final : public ddsbot::Node {
 public:
  TestNode(std::string fail_at, bool never_ready)
      : fail_at_(std::move(fail_at)), never_ready_(never_ready) {
    if (fail_at_ == "construct") throw std::runtime_error("test node: thrown in construction");
  }
  bool ready() override { return !never_ready_; }
  ddsbot::Verdict start(Clock::time_point now) override {
    started_ = now;
    return ddsbot::Verdict::carry_on();
  }
  ddsbot::Verdict react(Clock::time_point now) override {
    if (fail_at_ == "react" && now - started_ >= std::chrono::milliseconds(500)) {
      throw std::runtime_error("test node: thrown in react");
    }
    return ddsbot::Verdict::carry_on();
  }
  // Woken soon after start, so that a reaction happens without any input.
  std::optional<Clock::time_point> deadline() const override {
    return Clock::now() + std::chrono::milliseconds(10);
  }

 private:
  std::string fail_at_;
  bool never_ready_;
  Clock::time_point started_;
};

}  // namespace

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-test-node: a service that misbehaves on purpose", "test");
  std::string fail_at;
  bool never_ready = false;
  service.cli()
      .add_option("--fail-at", fail_at, "construct | react")
      ->check(CLI::IsMember({"construct", "react"}));
  service.cli().add_flag("--never-ready", never_ready, "never become ready");
  return service.run(argc, argv, [&](const ddsbot::config::Config&, ddsbot::NodeIo&) {
    return std::make_unique<TestNode>(fail_at, never_ready);
  });
}
