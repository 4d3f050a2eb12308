#include "ddsbot_uno_link/stamp_mapper.hpp"

namespace ddsbot::gateway {

RunSample StampMapper::map(std::uint32_t fw_seq, std::uint32_t fw_time_us) {
  // A sample number that goes back means the board restarted under us.
  if (!reset_ && fw_seq < fw_seq32_ && fw_seq32_ - fw_seq < 0x80000000u) reset_ = true;
  if (reset_) {
    reset_ = false;
    fw_seq64_ = fw_seq;
    fw_seq32_ = fw_seq;
    fw_time64_us_ = fw_time_us;
    fw_time32_us_ = fw_time_us;
    // The first session maps as it is; a later one continues after the last.
    if (last_) {
      offset_ = RunSample{last_->seq + 1 - fw_seq64_,
                          last_->stamp_ns + period_ns_ - fw_time64_us_ * 1000};
    }
  } else {
    // Differences modulo 2^32: micros() wraps every 71 minutes.
    const std::uint32_t dseq = fw_seq - fw_seq32_;
    if (dseq > 1) lost_ += dseq - 1;
    fw_seq64_ += dseq;
    fw_seq32_ = fw_seq;
    fw_time64_us_ += static_cast<std::uint32_t>(fw_time_us - fw_time32_us_);
    fw_time32_us_ = fw_time_us;
  }
  RunSample sample;
  sample.seq = offset_.seq + fw_seq64_;
  sample.stamp_ns = offset_.stamp_ns + fw_time64_us_ * 1000;
  last_ = sample;
  return sample;
}

std::int64_t StampMapper::stamp_of(std::uint32_t fw_time_us) const {
  // Signed distance from the last sample's time, modulo 2^32.
  const auto behind_us = static_cast<std::int32_t>(fw_time32_us_ - fw_time_us);
  return offset_.stamp_ns + (fw_time64_us_ - behind_us) * 1000;
}

}  // namespace ddsbot::gateway
