#include "ddsbot_node/reactor.hpp"

#include <exception>

namespace ddsbot {

namespace {
// Counts a step under way for as long as it runs, however it ends.
class InStep {
 public:
  explicit InStep(int& depth) : depth_(depth) { ++depth_; }
  ~InStep() { --depth_; }
  InStep(const InStep&) = delete;
  InStep& operator=(const InStep&) = delete;

 private:
  int& depth_;
};
}  // namespace

// A matched writer wakes the service's thread: READY may wait for one.
Reactor::Reactor()
    : listener_([this] { on_sample(); }, [this] { missed_.set_trigger_value(true); }) {}

Reactor::~Reactor() { disarm(); }

void Reactor::listen(eprosima::fastdds::dds::DataReader& reader) { listener_.listen_to(reader); }

void Reactor::arm(Step step) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  step_ = std::move(step);
  // Samples that came before are waiting in the readers: take them now.
  missed_.set_trigger_value(true);
}

void Reactor::disarm() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  step_ = nullptr;
}

Verdict Reactor::react(const Step& step) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (ended_) return *ended_;
  const InStep in_step(depth_);
  return step();  // throws to ServiceMain, as it would without a reactor
}

void Reactor::on_sample() {
  std::unique_lock<std::recursive_mutex> lock(mutex_, std::try_to_lock);
  // Not blocking: the holder may be waiting for the reader lock we hold.
  if (!lock.owns_lock() || depth_ > 0 || !step_ || ended_) {
    missed_.set_trigger_value(true);
    return;
  }
  Verdict verdict;
  try {
    const InStep in_step(depth_);
    verdict = step_();
  } catch (const std::exception& e) {
    // Not into Fast DDS's thread: the service's thread ends the run with it.
    verdict = Verdict::failed(e.what());
  }
  if (verdict.kind != Verdict::Kind::carry_on) {
    ended_ = verdict;
    missed_.set_trigger_value(true);  // the service's thread ends the run
  }
}

}  // namespace ddsbot
