// The quadrature decoder: every transition of the 4-state cycle, both
// directions, illegal double steps, and the mirrored mounting.
#include <gtest/gtest.h>

#include "ddsbot_quadrature.h"

namespace {

using ddsbot::encoder::QuadratureDecoder;

// The forward cycle with A leading B: (A, B) = 00, 10, 11, 01.
const bool kA[4] = {false, true, true, false};
const bool kB[4] = {false, false, true, true};

TEST(Quadrature, ForwardCycleCountsFourPerCycle) {
  QuadratureDecoder d;
  d.reset(false, false);
  for (int step = 1; step <= 400; ++step)
    d.update(kA[step % 4], kB[step % 4], 10u * static_cast<unsigned>(step));
  EXPECT_EQ(d.counts(), 400);  // 100 cycles: every edge of both channels
  EXPECT_EQ(d.edges(), 400);
  EXPECT_EQ(d.last_edge_us(), 4000u);
  EXPECT_EQ(d.errors(), 0);
}

TEST(Quadrature, EveryTransition) {
  // From each state: to the next is +1, to the previous -1, to itself 0, to
  // the opposite an error that moves nothing.
  for (int from = 0; from < 4; ++from) {
    const struct {
      int to;
      int counts;
      int errors;
    } cases[] = {
        {(from + 1) % 4, 1, 0}, {(from + 3) % 4, -1, 0}, {from, 0, 0}, {(from + 2) % 4, 0, 1}};
    for (const auto& c : cases) {
      QuadratureDecoder d;
      d.reset(kA[from], kB[from]);
      d.update(kA[c.to], kB[c.to], 5);
      EXPECT_EQ(d.counts(), c.counts) << from << " -> " << c.to;
      EXPECT_EQ(d.errors(), c.errors) << from << " -> " << c.to;
      EXPECT_EQ(d.edges(), c.counts == 0 ? 0 : 1);
    }
  }
}

TEST(Quadrature, BackwardsAndMirrored) {
  QuadratureDecoder d;
  d.reset(false, false);
  for (int step = 1; step <= 8; ++step) d.update(kA[(4 - step % 4) % 4], kB[(4 - step % 4) % 4], 1);
  EXPECT_EQ(d.counts(), -8);
  // The mirrored wheel: the same pulses count the other way.
  QuadratureDecoder mirrored;
  mirrored.set_inverted(true);
  mirrored.reset(false, false);
  for (int step = 1; step <= 8; ++step) mirrored.update(kA[step % 4], kB[step % 4], 1);
  EXPECT_EQ(mirrored.counts(), -8);
}

TEST(Quadrature, EdgesSinceTheLastSampleAreCleared) {
  QuadratureDecoder d;
  d.reset(false, false);
  d.update(true, false, 100);
  d.update(true, true, 200);
  EXPECT_EQ(d.edges(), 2);
  d.clear_edges();
  EXPECT_EQ(d.edges(), 0);
  EXPECT_EQ(d.counts(), 2);           // counts stay
  EXPECT_EQ(d.last_edge_us(), 200u);  // and so does the last edge's time
}

}  // namespace
