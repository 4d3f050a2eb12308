// One wheel's encoder sample, as a controller receives it.
#pragma once

#include <cstdint>

namespace ddsbot::core {

struct WheelStateSample {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  double position_rad = 0.0;
  std::int64_t counts = 0;
  std::int64_t last_edge_stamp_ns = 0;  // when the counts last changed
  std::int64_t last_edge_counts = 0;    // to what
  std::uint32_t edges = 0;              // changes during the tick that ended at stamp_ns
};

}  // namespace ddsbot::core
