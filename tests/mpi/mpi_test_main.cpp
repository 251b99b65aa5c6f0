// GoogleTest main for the tests under mpirun: MPI around the tests, output from rank 0 only
// (the others' failures still count), exit code non-zero if any rank failed.
#include <gtest/gtest.h>
#include <mpi.h>

#include "ghostfsi/parallel/communicator.hpp"

int main(int argc, char** argv) {
  ghostfsi::parallel::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  const auto& comm = ghostfsi::parallel::Communicator::world();
  if (!comm.is_root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  const double failed = comm.max(rc != 0 ? 1.0 : 0.0);
  if (failed > 0.0 && rc == 0 && comm.is_root())
    std::fprintf(stderr, "a test failed on another rank\n");
  return failed > 0.0 ? 1 : 0;
}
