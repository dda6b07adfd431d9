// MPI's calls for MpiSession (liblesplan_bench_mpi.so; see mpi_transport.h).
#include "bench_lib/mpi/mpi_transport.h"

#include <mpi.h>

namespace lesplan::bench::mpi {
namespace {

bool init(int* rank, int* size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    return false;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return true;
}

void finalize() { MPI_Finalize(); }

void send(int to, int tag, const char* bytes, int count) {
  MPI_Send(bytes, count, MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

bool probe(int from, int* source, int* tag, int* count) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  MPI_Get_count(&status, MPI_BYTE, count);
  *source = status.MPI_SOURCE;
  *tag = status.MPI_TAG;
  return true;
}

void receive(int source, int tag, char* bytes, int count) {
  MPI_Recv(bytes, count, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void broadcastSize(std::uint64_t* value) { MPI_Bcast(value, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD); }

void broadcastBytes(char* bytes, int count) {
  MPI_Bcast(bytes, count, MPI_BYTE, 0, MPI_COMM_WORLD);
}

int maxOverRanks(int value) {
  int out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

}  // namespace
}  // namespace lesplan::bench::mpi

extern "C" const lesplan::bench::mpi::MpiTransportApi* lesplan_bench_mpi_transport() {
  namespace m = lesplan::bench::mpi;
  static const m::MpiTransportApi api{
      m::kMpiTransportAbi, &m::init,          &m::finalize,       &m::send,        &m::probe,
      &m::receive,         &m::broadcastSize, &m::broadcastBytes, &m::maxOverRanks};
  return &api;
}
