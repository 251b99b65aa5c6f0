// One particle's whole ghost set as the ghost pass builds it, for the tests: its candidates,
// visible pieces and ghosts, each step expected to succeed.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "ghostfsi/kernels/ghost_particles.hpp"

namespace ghost_test {

// The scenes' scale: spacing 1, h = 1.3 dx, support R = 2h, walls reaching well past the disc.
inline constexpr double kDx = 1.0;
inline constexpr double kH = 1.3 * kDx;
inline constexpr double kR = 2.0 * kH;
inline constexpr double kL = 3.0 * kR;

struct GhostSet {
  std::vector<ghostfsi::kernels::Ghost> ghosts;
  ghostfsi::kernels::PieceList pieces;
  ghostfsi::kernels::CandidateList cands;
  ghostfsi::kernels::GhostResult result;
  [[nodiscard]] double area() const {
    double a = 0.0;
    for (const auto& g : ghosts) a += g.vol;
    return a;
  }
};

inline GhostSet ghosts_for(const std::vector<ghostfsi::kernels::GhostSegment>& segs,
                           ghostfsi::kernels::Vec2 xi, double R, double a_cr) {
  using namespace ghostfsi::kernels;
  GhostSet s;
  EXPECT_EQ(select_candidates(segs.data(), static_cast<int>(segs.size()), xi, R, s.cands),
            GhostStatus::ok);
  EXPECT_EQ(visible_pieces(s.cands, xi, R, s.pieces), GhostStatus::ok);
  s.ghosts.resize(static_cast<std::size_t>(ghost_count_bound(R, a_cr, s.pieces.size())));
  GhostSink sink{s.ghosts.data(), static_cast<int>(s.ghosts.size()), 0};
  s.result = make_ghosts(xi, R, a_cr, s.cands, sink);
  EXPECT_EQ(s.result.status, GhostStatus::ok);
  s.ghosts.resize(static_cast<std::size_t>(sink.size));
  return s;
}

}  // namespace ghost_test
