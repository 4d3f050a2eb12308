// A quadrature decoder counting every edge of both channels: 64 counts per
// motor turn, 3200 per wheel turn behind the 50:1 gearbox. Counting only A's
// edges would halve that.
//
// With A leading B the channel states run 00 -> 10 -> 11 -> 01 -> 00 (+1 per
// step); the other way round is -1. Both channels changing at once is a step
// that cannot happen between two edges: it is counted as a decoder error
// (an edge was missed) and moves nothing.
#ifndef DDSBOT_QUADRATURE_H
#define DDSBOT_QUADRATURE_H

#include <stdint.h>

namespace ddsbot {
namespace encoder {

class QuadratureDecoder {
 public:
  QuadratureDecoder()
      : state_(0), inverted_(false), counts_(0), errors_(0), edges_(0), last_edge_us_(0) {}

  // Starts from the channels' levels without counting.
  void reset(bool a, bool b) { state_ = encode(a, b); }
  // A mirrored wheel counts the other way, so both count up going forward.
  void set_inverted(bool inverted) { inverted_ = inverted; }

  // Called on every edge of either channel with both levels and the time.
  void update(bool a, bool b, uint32_t now_us) {
    const uint8_t next = encode(a, b);
    const int8_t step = kStep[(state_ << 2) | next];
    state_ = next;
    if (step == 0) return;  // no change: the other wheel's pin fired
    if (step == kIllegal) {
      ++errors_;
      return;
    }
    counts_ += inverted_ ? -step : step;
    ++edges_;
    last_edge_us_ = now_us;
  }

  int32_t counts() const { return counts_; }
  uint16_t errors() const { return errors_; }
  uint16_t edges() const { return edges_; }
  uint32_t last_edge_us() const { return last_edge_us_; }
  void clear_edges() { edges_ = 0; }

 private:
  static uint8_t encode(bool a, bool b) { return static_cast<uint8_t>((a ? 2 : 0) | (b ? 1 : 0)); }

  static const int8_t kIllegal = 2;
  // kStep[from * 4 + to]; states are (A << 1) | B.
  static constexpr int8_t kStep[16] = {
      0,        -1,       +1,       kIllegal,  // from 00: to 01 is backwards, to 10 forwards
      +1,       0,        kIllegal, -1,        // from 01: to 00 forwards, to 11 backwards
      -1,       kIllegal, 0,        +1,        // from 10: to 00 backwards, to 11 forwards
      kIllegal, +1,       -1,       0,         // from 11: to 01 forwards, to 10 backwards
  };

  volatile uint8_t state_;
  bool inverted_;
  volatile int32_t counts_;
  volatile uint16_t errors_;
  volatile uint16_t edges_;
  volatile uint32_t last_edge_us_;
};

// C++11 needs the out-of-class definition of a constexpr static member that
// is odr-used (indexed at run time).
#if __cplusplus < 201703L
constexpr int8_t QuadratureDecoder::kStep[16];
#endif

}  // namespace encoder
}  // namespace ddsbot

#endif
