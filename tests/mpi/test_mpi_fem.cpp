// The distributed internal-force pass (METIS element partition, nodal forces summed over the
// ranks) against the serial pass, on the Turek-Hron CSM bar. Run with mpirun -np 1, 2, 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "../fem/csm_bar.hpp"
#include "fem/meshers.hpp"
#include "fem/selection.hpp"
#include "fem/structure.hpp"
#include "ghostfsi/parallel/communicator.hpp"
#include "ghostfsi/parallel/element_partition.hpp"

namespace ghostfsi::fem {
namespace {

const parallel::Communicator& comm() {
  return parallel::Communicator::world();
}

StructureSpec csm3() {
  return testing::csm_bar();
}

// max |a - b| over the entries [from, to) of two state vectors, and max |a| there.
std::array<double, 2> max_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     std::size_t from, std::size_t to) {
  double d = 0.0, s = 0.0;
  for (std::size_t k = from; k < to; ++k) {
    d = std::max(d, std::abs(a[k] - b[k]));
    s = std::max(s, std::abs(a[k]));
  }
  return {d, s};
}

TEST(MpiCommunicator, SumIsInRankOrderAndTheSameEverywhere) {
  // 0.1 (r + 1) added in rank order on every rank, compared with the same loop done here.
  double v[2] = {0.1 * (comm().rank() + 1), 1.0};
  comm().sum(v, 2);
  double expect = 0.0;
  for (int r = 0; r < comm().size(); ++r) expect += 0.1 * (r + 1);
  EXPECT_EQ(v[0], expect);
  EXPECT_EQ(v[1], static_cast<double>(comm().size()));
  EXPECT_EQ(comm().max(static_cast<double>(comm().rank())), comm().size() - 1.0);
  EXPECT_EQ(comm().min(static_cast<double>(comm().rank())), 0.0);
}

TEST(MpiFem, MetisPartitionCoversEveryElementOnce) {
  Structure s(csm3());
  const auto quads = s.deformable_quads();
  const auto part = parallel::partition_elements(quads, s.num_nodes(), comm().size());
  ASSERT_EQ(part.size(), quads.size());
  std::vector<int> count(comm().size(), 0);
  for (int p : part) {
    ASSERT_GE(p, 0);
    ASSERT_LT(p, comm().size());
    ++count[p];
  }
  // Balanced by METIS within its default 3 % load imbalance (160 elements).
  for (int c : count) EXPECT_NEAR(c, 160.0 / comm().size(), 0.03 * 160.0 / comm().size() + 1.0);
  Structure d(csm3());
  d.distribute(comm(), part);
  const double owned = comm().sum(static_cast<double>(d.owned_elements()));
  EXPECT_EQ(owned, 160.0);
}

// One step, then 300 steps (0.3 s) of the undamped CSM3 bar, serial and distributed.
// Bound: a node's internal force is the sum of at most 4 element contributions; the ranks add
// their parts in another grouping than the serial element loop, which changes the sum by a
// few ulps of the largest contribution, and the contributions are at most about 10 times the
// largest net nodal force here (measured: 1.3e-15 relative at np 2 and 3). 1e-13 of the
// largest nodal force is that with margin. Over 300 steps the elastic dynamics carries such
// differences along without amplifying them much (measured in MPI_STATUS.md); 1e-10 of the
// largest displacement bounds it.
TEST(MpiFem, DistributedInternalForcesMatchSerialToRoundOff) {
  Structure serial(csm3()), dist(csm3());
  const auto part =
      parallel::partition_elements(dist.deformable_quads(), dist.num_nodes(), comm().size());
  dist.distribute(comm(), part);
  const std::size_t n = static_cast<std::size_t>(serial.num_nodes());
  serial.advance(1e-3, 0.0);
  dist.advance(1e-3, 0.0);
  dist.gather_element_state();
  auto a = serial.state(), b = dist.state();
  ASSERT_EQ(a.size(), b.size());
  const auto f = max_difference(a, b, 4 * n, 6 * n);  // fint_x, fint_y
  ASSERT_GT(f[1], 0.0);
  if (comm().size() == 1) {
    EXPECT_EQ(a, b);  // one part: the same elements in the same order, bit for bit
  }
  EXPECT_LE(f[0], 1e-13 * f[1]) << "internal forces differ by " << f[0] / f[1] << " relative";
  if (comm().is_root())
    std::printf("[np %d] step 1: fint max diff %.3g relative\n", comm().size(), f[0] / f[1]);

  for (int k = 1; k < 300; ++k) {
    serial.advance(1e-3, 1e-3 * k);
    dist.advance(1e-3, 1e-3 * k);
  }
  dist.gather_element_state();
  a = serial.state();
  b = dist.state();
  std::vector<double> ua(2 * n), ub(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    ua[i] = a[i] - serial.x0()[i];
    ua[n + i] = a[n + i] - serial.y0()[i];
    ub[i] = b[i] - serial.x0()[i];
    ub[n + i] = b[n + i] - serial.y0()[i];
  }
  const auto u = max_difference(ua, ub, 0, 2 * n);
  const auto f2 = max_difference(a, b, 4 * n, 6 * n);
  if (comm().size() == 1) {
    EXPECT_EQ(a, b);
  }
  EXPECT_GT(u[1], 1e-3);  // the bar has moved
  EXPECT_LE(u[0], 1e-10 * u[1]) << "displacements differ by " << u[0] / u[1] << " relative";
  if (comm().is_root())
    std::printf("[np %d] 0.3 s: displacement max diff %.3g, fint %.3g relative (|u| max %.4g m)\n",
                comm().size(), u[0] / u[1], f2[0] / f2[1], u[1]);
  // Every rank holds the same structure, bit for bit (the sums are in rank order everywhere).
  std::vector<double> root = b;
  comm().broadcast(root.data(), root.size());
  EXPECT_EQ(root, b);
}

}  // namespace
}  // namespace ghostfsi::fem
