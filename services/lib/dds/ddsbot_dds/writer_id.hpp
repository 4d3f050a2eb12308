// The number a writer is known by on both sides: its readers compute it from
// a sample's publication handle, the writer from its own instance handle
// (both are its GUID).
#pragma once

#include <cstddef>
#include <cstdint>
#include <fastdds/rtps/common/InstanceHandle.h>

namespace ddsbot::dds {

inline std::uint64_t writer_id(const eprosima::fastdds::dds::InstanceHandle_t& handle) {
  // FNV-1a over the handle's 16 bytes.
  std::uint64_t hash = 1469598103934665603ULL;
  for (std::size_t i = 0; i < 16; ++i) {
    hash = (hash ^ static_cast<std::uint8_t>(handle.value[i])) * 1099511628211ULL;
  }
  return hash;
}

}  // namespace ddsbot::dds
