#pragma once

#include <fastdds/rtps/common/Time_t.h>

#include <chrono>
#include <cstdint>

namespace ddsbot::dds {

// std::chrono to Fast DDS's {seconds, nanoseconds}; negative spans become 0.
inline eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds span) {
  if (span.count() < 0) span = std::chrono::nanoseconds::zero();
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(span);
  const auto nanos = span - seconds;
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                        static_cast<std::uint32_t>(nanos.count()));
}

}  // namespace ddsbot::dds
