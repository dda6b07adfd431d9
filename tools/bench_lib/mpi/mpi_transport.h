#pragma once
/// @file mpi_transport.h
/// The boundary between MpiSession and the library that links MPI (liblesplan_bench_mpi.so,
/// mpi_transport.cpp): the only code that includes <mpi.h>. `lesplan bench` loads it
/// (bench_lib/tool_module.h) only when an MPI launcher started the process, so that every other
/// run never maps OpenMPI. Plain C types only: MPI's calls, one function each.

#include <cstddef>
#include <cstdint>

namespace lesplan::bench::mpi {

/// MPI_COMM_WORLD's calls. Every function is called from the thread that called init() only.
struct MpiTransportApi {
  std::size_t abi;  ///< kMpiTransportAbi of the library's build
  /// MPI_Init_thread (MPI_THREAD_FUNNELED), then this rank and the number of ranks; false when
  /// MPI_Init_thread fails.
  bool (*init)(int* rank, int* size);
  void (*finalize)();
  /// Blocking send of `count` bytes to rank `to` with `tag`.
  void (*send)(int to, int tag, const char* bytes, int count);
  /// Whether a message from `from` (any rank: -1) has arrived; if so its source, tag and size.
  bool (*probe)(int from, int* source, int* tag, int* count);
  /// Receives the message probe() reported into `bytes` (`count` bytes).
  void (*receive)(int source, int tag, char* bytes, int count);
  /// Rank 0's value on every rank (collective).
  void (*broadcastSize)(std::uint64_t* value);
  /// Rank 0's `count` bytes on every rank (collective).
  void (*broadcastBytes)(char* bytes, int count);
  /// The maximum of `value` over the ranks (collective).
  int (*maxOverRanks)(int value);
};

inline constexpr std::size_t kMpiTransportAbi = 1 + sizeof(MpiTransportApi);

/// The library's file and its entry function: extern "C" const MpiTransportApi* NAME().
inline constexpr const char* kMpiTransportFile = "liblesplan_bench_mpi.so";
inline constexpr const char* kMpiTransportEntry = "lesplan_bench_mpi_transport";
using MpiTransportEntry = const MpiTransportApi* (*)();

/// The transport, loaded on first use; throws Error when the library is missing, cannot be
/// loaded (dlerror()'s message) or comes from another build.
[[nodiscard]] const MpiTransportApi& mpiTransport();

}  // namespace lesplan::bench::mpi
