#pragma once
/// @file mpi_session.h
/// MPI for `lesplan bench` (builds with LESPLAN_WITH_MPI): initialization and the messages between
/// rank 0 (the writer) and the other ranks (workers). Only the thread that initialized MPI calls
/// it (MPI_THREAD_FUNNELED); the trial threads never do.
///
/// Protocol: a worker sends kHello (its thread count), then one kResult per trial it was sent
/// (kTask); rank 0 sends kStop when it has no trial left for it, and the worker answers kBye
/// once its threads are joined. Rank 0 receives every message before MPI is finalized.

#include <cstdint>
#include <optional>
#include <string>

namespace lesplan::bench::mpi {

struct MpiTransportApi;

enum class Tag : int { kHello = 1, kTask = 2, kResult = 3, kStop = 4, kBye = 5 };

/// A message: who sent it, its tag and its bytes.
struct Message {
  int source = 0;
  Tag tag = Tag::kHello;
  std::string bytes;
};

/// MPI_Init_thread in the constructor, MPI_Finalize in finalize() or the destructor. One per
/// process. MPI's calls go through mpiTransport() (mpi_transport.h), which the constructor loads:
/// it throws Error when that library is missing or MPI_Init_thread fails.
class MpiSession final {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// Sends `bytes` to rank `to` (blocking until the buffer may be reused).
  void send(int to, Tag tag, const std::string& bytes) const;
  /// The next message from `from` (any rank: -1), if one has arrived.
  [[nodiscard]] std::optional<Message> tryReceive(int from = -1) const;
  /// Rank 0's `text` on every rank (collective: every rank calls it).
  [[nodiscard]] std::string broadcast(const std::string& text) const;
  /// Whether `flag` is true on some rank (collective).
  [[nodiscard]] bool anyRank(bool flag) const;
  /// Ends MPI (once; collective).
  void finalize();

 private:
  const MpiTransportApi* mpi_;
  int rank_ = 0;
  int size_ = 1;
  bool finalized_ = false;
};

/// Whether an MPI launcher (mpirun, mpiexec, srun) started this process.
[[nodiscard]] bool launchedByMpi();

}  // namespace lesplan::bench::mpi
