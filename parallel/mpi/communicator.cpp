// MPI implementation of parallel::Communicator (compiled only with -DGHOSTFSI_MPI=ON).
#include "ghostfsi/parallel/communicator.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>

namespace ghostfsi::parallel {

const Communicator& Communicator::world() {
  static const Communicator c = [] {
    Communicator w;
    MPI_Comm_rank(MPI_COMM_WORLD, &w.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &w.size_);
    return w;
  }();
  return c;
}

const Communicator& Communicator::single() {
  static const Communicator c;  // rank 0 of 1: every operation returns before calling MPI
  return c;
}

void Communicator::sum(double* v, std::size_t n) const {
  if (size_ == 1 || n == 0) return;
  // Gather everything and add in rank order: the same bits on every rank and in every run.
  scratch_.resize(n * static_cast<std::size_t>(size_));
  MPI_Allgather(v, static_cast<int>(n), MPI_DOUBLE, scratch_.data(), static_cast<int>(n),
                MPI_DOUBLE, MPI_COMM_WORLD);
  for (std::size_t k = 0; k < n; ++k) {
    double s = scratch_[k];
    for (int r = 1; r < size_; ++r) s += scratch_[static_cast<std::size_t>(r) * n + k];
    v[k] = s;
  }
}

double Communicator::max(double v) const {
  max(&v, 1);
  return v;
}

void Communicator::max(double* v, std::size_t n) const {
  if (size_ == 1 || n == 0) return;
  // max and min are exact, so the library's reduction order does not matter.
  MPI_Allreduce(MPI_IN_PLACE, v, static_cast<int>(n), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}

double Communicator::min(double v) const {
  if (size_ == 1) return v;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return v;
}

void Communicator::exchange(const std::vector<std::vector<double>>& send, std::vector<double>& recv,
                            std::vector<int>& recv_counts) const {
  const int p = size_;
  if (p == 1) {
    recv = send[0];
    recv_counts.assign(1, static_cast<int>(recv.size()));
    return;
  }
  // Reused between calls (once per step or more): no allocation once they have grown.
  auto& send_counts = send_counts_;
  auto& sdispl = sdispl_;
  auto& rdispl = rdispl_;
  send_counts.assign(p, 0);
  sdispl.assign(p, 0);
  rdispl.assign(p, 0);
  recv_counts.assign(p, 0);
  for (int r = 0; r < p; ++r) send_counts[r] = static_cast<int>(send[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int stotal = 0, rtotal = 0;
  for (int r = 0; r < p; ++r) {
    sdispl[r] = stotal;
    rdispl[r] = rtotal;
    stotal += send_counts[r];
    rtotal += recv_counts[r];
  }
  auto& flat = flat_;
  flat.resize(static_cast<std::size_t>(stotal));
  for (int r = 0; r < p; ++r) std::copy(send[r].begin(), send[r].end(), flat.begin() + sdispl[r]);
  recv.resize(static_cast<std::size_t>(rtotal));
  MPI_Alltoallv(flat.data(), send_counts.data(), sdispl.data(), MPI_DOUBLE, recv.data(),
                recv_counts.data(), rdispl.data(), MPI_DOUBLE, MPI_COMM_WORLD);
}

void Communicator::gather(const std::vector<double>& local, std::vector<double>& all,
                          std::vector<int>& counts) const {
  if (size_ == 1) {
    all = local;
    counts.assign(1, static_cast<int>(local.size()));
    return;
  }
  const int n = static_cast<int>(local.size());
  std::vector<int> c(size_);
  MPI_Gather(&n, 1, MPI_INT, c.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> displ(size_, 0);
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    displ[r] = total;
    total += c[r];
  }
  if (rank_ == 0) {
    all.resize(static_cast<std::size_t>(total));
    counts = c;
  } else {
    all.clear();
    counts.clear();
  }
  MPI_Gatherv(local.data(), n, MPI_DOUBLE, all.data(), c.data(), displ.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
}

void Communicator::broadcast(double* v, std::size_t n) const {
  if (size_ == 1) return;
  MPI_Bcast(v, static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void Communicator::barrier() const {
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void Communicator::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

MpiSession::MpiSession(int& argc, char**& argv) {
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) MPI_Init(&argc, &argv);
}

MpiSession::~MpiSession() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

}  // namespace ghostfsi::parallel
