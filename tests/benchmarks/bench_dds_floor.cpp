// What Fast DDS costs per sample when nothing else does: a writer and a
// reader in one process, the sample written and taken in the same thread, so
// no wake-up, no copy between processes and no socket is in the figure. It is
// the floor under any DDS graph, however its nodes are placed, and it is set
// against what one tick of the in-process prediction costs (bench_core's
// BM_PlantStep plus two BM_WheelControlLoop): see docs/performance.md, Sweeps.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

#include "ddsbot_config/config.hpp"
#include "ddsbot_dds/participant.hpp"
#include "msg/WheelPubSubTypes.h"

namespace {

using ddsbot::dds::Channel;
using ddsbot::dds::Participant;
using StateType = ddsbot::msg::WheelStatePubSubType;

// The highest domain there is, which no test and no default uses (ddsbot
// bench takes 228-230): a benchmark beside a live graph must not match it.
constexpr int kDomain = ddsbot::config::kMaxDomainId;

// The reader matched to the writer: local matching is done by Fast DDS's own
// threads, so wait for it (bounded) before anything is timed.
template <typename Writer>
void wait_matched(Writer& writer) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (writer.matched_readers() == 0) {
    if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("reader not matched");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// range(0): the reader's channel (0 latest = best effort, as the control
// path reads; 1 stream = reliable, as odometry and the recorder read). Both
// on the writer's participant: between two participants of one process
// Fast DDS 2.9.1 matched one side before the other, and some samples then
// went the long way, so that figure was not the floor.
void BM_WriteThenTake(benchmark::State& state) {
  const Channel channel = state.range(0) == 0 ? Channel::latest : Channel::stream;
  Participant participant(kDomain, "floor", "floor");
  auto writer = participant.make_writer<StateType>("floor/state", Channel::stream);
  auto reader = participant.make_reader<StateType>("floor/state", channel);
  wait_matched(writer);

  ddsbot::msg::WheelState sample;
  ddsbot::msg::WheelState taken;
  std::uint64_t seq = 0;
  std::int64_t missing = 0;
  for (auto _ : state) {
    sample.header().seq(seq++);
    writer.write(sample);
    if (!reader.take(taken)) ++missing;
    benchmark::DoNotOptimize(taken);
  }
  // Within one participant, intra-process delivery is synchronous in Fast DDS
  // 2.x: every sample is there when write returns. A count here would say the
  // figure is not only the write and the take.
  state.counters["not_yet_there"] = static_cast<double>(missing);
}
BENCHMARK(BM_WriteThenTake)
    ->ArgName("reliable")
    ->Arg(0)
    ->Arg(1)
    ->MinTime(1.0);

}  // namespace
