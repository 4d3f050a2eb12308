// The reactor's rules: where a step runs, and that the receive thread never
// blocks on the service's thread (which may hold the lock while it takes from
// the very reader whose lock the receive thread holds).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>

#include "ddsbot_node/reactor.hpp"
#include "ddsbot_dds/participant.hpp"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot {
namespace {

using namespace std::chrono_literals;

TEST(Reactor, UnarmedASampleOnlyWakesTheServiceThread) {
  Reactor reactor;
  reactor.on_sample();
  EXPECT_TRUE(reactor.missed().get_trigger_value());
  int steps = 0;
  EXPECT_EQ(reactor.react([&] { return ++steps, Verdict::carry_on(); }).kind,
            Verdict::Kind::carry_on);
  EXPECT_EQ(steps, 1);  // the service's thread ran it
}

TEST(Reactor, ArmedASampleRunsTheStepWhereItArrives) {
  Reactor reactor;
  int steps = 0;
  reactor.arm([&] { return ++steps, Verdict::carry_on(); });
  reactor.missed().set_trigger_value(false);  // arm asks for one catch-up reaction
  std::thread receive([&] { reactor.on_sample(); });
  receive.join();
  EXPECT_EQ(steps, 1);
  EXPECT_FALSE(reactor.missed().get_trigger_value());
  reactor.disarm();
  reactor.on_sample();
  EXPECT_EQ(steps, 1);  // disarmed: nothing runs in the receive thread
  EXPECT_TRUE(reactor.missed().get_trigger_value());
}

TEST(Reactor, TheReceiveThreadDoesNotWaitForTheServiceThread) {
  Reactor reactor;
  std::atomic<int> steps{0};
  reactor.arm([&] { return ++steps, Verdict::carry_on(); });
  reactor.missed().set_trigger_value(false);
  std::promise<void> holding;
  std::promise<void> release;
  std::thread service([&] {
    reactor.exclusive([&] {
      holding.set_value();
      release.get_future().wait();
      return 0;
    });
  });
  holding.get_future().wait();
  // With the lock held elsewhere, on_sample returns at once: the sample is
  // left to the service's thread, which is told so.
  auto receive = std::async(std::launch::async, [&] { reactor.on_sample(); });
  EXPECT_EQ(receive.wait_for(5s), std::future_status::ready);
  EXPECT_EQ(steps.load(), 0);
  EXPECT_TRUE(reactor.missed().get_trigger_value());
  release.set_value();
  service.join();
}

TEST(Reactor, AStepIsNeverRunInsideItself) {
  Reactor reactor;
  int steps = 0;
  // A step whose own write delivers to one of its readers in the same thread
  // (Fast DDS's intra-process delivery): that sample waits for the next wake.
  reactor.arm([&] {
    ++steps;
    reactor.on_sample();
    return Verdict::carry_on();
  });
  reactor.missed().set_trigger_value(false);
  reactor.on_sample();
  EXPECT_EQ(steps, 1);
  EXPECT_TRUE(reactor.missed().get_trigger_value());
}

TEST(Reactor, AVerdictReachedInTheReceiveThreadEndsTheServiceThread) {
  Reactor reactor;
  reactor.arm([] { return Verdict::finished(); });
  reactor.missed().set_trigger_value(false);
  reactor.on_sample();
  EXPECT_TRUE(reactor.missed().get_trigger_value());
  bool ran_here = false;
  EXPECT_EQ(reactor.react([&] { return ran_here = true, Verdict::carry_on(); }).kind,
            Verdict::Kind::finished);
  EXPECT_FALSE(ran_here);
  reactor.on_sample();  // a later sample runs nothing more
}

TEST(Reactor, AStepThatThrowsInTheReceiveThreadFailsTheRun) {
  Reactor reactor;
  reactor.arm([]() -> Verdict { throw std::runtime_error("bad sample"); });
  reactor.missed().set_trigger_value(false);
  reactor.on_sample();  // must not throw into the receive thread
  EXPECT_TRUE(reactor.missed().get_trigger_value());
  const Verdict verdict = reactor.react([] { return Verdict::carry_on(); });
  EXPECT_EQ(verdict.kind, Verdict::Kind::failed);
  EXPECT_EQ(verdict.why, "bad sample");
}

TEST(Reactor, AStepThatThrowsInTheServiceThreadThrowsThereAndLeavesNoTrace) {
  Reactor reactor;
  int steps = 0;
  reactor.arm([&] { return ++steps, Verdict::carry_on(); });
  // To ServiceMain's catch, as without a reactor.
  EXPECT_THROW(reactor.react([]() -> Verdict { throw std::logic_error("here"); }),
               std::logic_error);
  reactor.on_sample();
  EXPECT_EQ(steps, 1);  // the thrown step no longer counts as one under way
}

TEST(Reactor, ASampleOnAListenedReaderRunsTheStep) {
  Reactor reactor;
  dds::Participant participant(188, "reactor_test", "reactor-test");
  auto reader =
      participant.make_reader<msg::WheelStatePubSubType>("reactor/state", dds::Channel::stream);
  reactor.listen(*reader.entity());
  auto writer =
      participant.make_writer<msg::WheelStatePubSubType>("reactor/state", dds::Channel::stream);
  std::promise<std::uint64_t> taken;
  bool told = false;
  reactor.arm([&] {
    msg::WheelState state;
    if (!told && reader.take(state)) {
      told = true;
      taken.set_value(state.header().seq());
    }
    return Verdict::carry_on();
  });
  msg::WheelState state;
  state.header().seq(42);
  // The writer may not have matched the reader yet: write until it has it.
  auto result = taken.get_future();
  for (int i = 0; i < 200 && result.wait_for(0s) != std::future_status::ready; ++i) {
    writer.write(state);
    result.wait_for(10ms);
  }
  ASSERT_EQ(result.wait_for(5s), std::future_status::ready);
  EXPECT_EQ(result.get(), 42u);
  reactor.disarm();
}

}  // namespace
}  // namespace ddsbot
