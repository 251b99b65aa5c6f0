// The ranks of a run as the solver sees them: rank, size and the few collectives it needs.
// In the serial build (no GHOSTFSI_HAVE_MPI) this is a single-rank object whose operations are
// inline identities, so the solver's code carries no #ifdef and the serial results cannot
// change; with -DGHOSTFSI_MPI=ON the operations are MPI calls on MPI_COMM_WORLD
// (parallel/mpi/communicator.cpp).
//
// Sums are deterministic and identical on every rank: each rank's values are gathered and
// added in rank order, whatever algorithm the MPI library picks for MPI_Allreduce (which may
// differ between ranks and runs). A replicated structure integrated on every rank from summed
// forces then stays bit for bit the same everywhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostfsi::parallel {

class Communicator {
 public:
  // The world communicator (MPI must be initialised, see MpiSession).
  static const Communicator& world();
  // One rank that talks to nobody: a serial reference inside an MPI program (tests).
  static const Communicator& single();

#ifdef GHOSTFSI_HAVE_MPI
  [[nodiscard]] int rank() const {
    return rank_;
  }
  [[nodiscard]] int size() const {
    return size_;
  }
  // v[k] = sum over ranks of v[k], added in rank order.
  void sum(double* v, std::size_t n) const;
  [[nodiscard]] double max(double v) const;
  [[nodiscard]] double min(double v) const;
  void max(double* v, std::size_t n) const;
  // recv = what every rank sent to this one, in rank order; recv_counts[r] values came from r.
  // send[r] goes to rank r (send.size() == size()).
  void exchange(const std::vector<std::vector<double>>& send, std::vector<double>& recv,
                std::vector<int>& recv_counts) const;
  // On rank 0: all = every rank's `local` concatenated in rank order (counts per rank);
  // elsewhere all and counts are left empty.
  void gather(const std::vector<double>& local, std::vector<double>& all,
              std::vector<int>& counts) const;
  void broadcast(double* v, std::size_t n) const;  // from rank 0
  void barrier() const;
  [[noreturn]] void abort(int code) const;
#else
  [[nodiscard]] int rank() const {
    return 0;
  }
  [[nodiscard]] int size() const {
    return 1;
  }
  void sum(double*, std::size_t) const {}
  [[nodiscard]] double max(double v) const {
    return v;
  }
  [[nodiscard]] double min(double v) const {
    return v;
  }
  void max(double*, std::size_t) const {}
  void exchange(const std::vector<std::vector<double>>& send, std::vector<double>& recv,
                std::vector<int>& recv_counts) const {
    recv = send[0];
    recv_counts.assign(1, static_cast<int>(recv.size()));
  }
  void gather(const std::vector<double>& local, std::vector<double>& all,
              std::vector<int>& counts) const {
    all = local;
    counts.assign(1, static_cast<int>(local.size()));
  }
  void broadcast(double*, std::size_t) const {}
  void barrier() const {}
#endif
  [[nodiscard]] bool is_root() const {
    return rank() == 0;
  }
  [[nodiscard]] double sum(double v) const {
    sum(&v, 1);
    return v;
  }

 private:
  int rank_ = 0, size_ = 1;
#ifdef GHOSTFSI_HAVE_MPI
  mutable std::vector<double> scratch_;  // gathered values of sum(), reused
  mutable std::vector<double> flat_;     // exchange(): the send buffers end to end
  mutable std::vector<int> send_counts_, sdispl_, rdispl_;
#endif
};

// MPI_Init / MPI_Finalize around main (a no-op in the serial build).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
#ifdef GHOSTFSI_HAVE_MPI
  ~MpiSession();  // MPI_Finalize
#else
  ~MpiSession() = default;
#endif
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

#ifndef GHOSTFSI_HAVE_MPI
inline const Communicator& Communicator::world() {
  static const Communicator c;
  return c;
}
inline const Communicator& Communicator::single() {
  return world();
}
inline MpiSession::MpiSession(int&, char**&) {}
#endif

}  // namespace ghostfsi::parallel
