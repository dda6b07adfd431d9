#include "bench_lib/mpi/mpi_session.h"

#include <cstdlib>

#include "bench_lib/mpi/mpi_transport.h"
#include "bench_lib/tool_module.h"
#include "lesplan/core/types.h"

namespace lesplan::bench::mpi {

const MpiTransportApi& mpiTransport() {
  static const MpiTransportApi* api = [] {  // loaded once per process (thread-safe)
    std::string missing;
    // RTLD_GLOBAL: OpenMPI's components resolve their symbols against libmpi.
    void* entry = loadToolModule({kMpiTransportFile, kMpiTransportEntry, true}, &missing);
    if (entry == nullptr) {
      throw Error("this process was started by an MPI launcher, but MPI's library " +
                  std::string(kMpiTransportFile) + " is not installed (looked for " + missing +
                  ")");
    }
    const MpiTransportApi* a = reinterpret_cast<MpiTransportEntry>(entry)();
    if (a->abi != kMpiTransportAbi) {
      throw Error(std::string(kMpiTransportFile) + " is from another build of lesplan");
    }
    return a;
  }();
  return *api;
}

MpiSession::MpiSession() : mpi_(&mpiTransport()) {
  if (!mpi_->init(&rank_, &size_)) throw Error("MPI_Init_thread failed");
}

MpiSession::~MpiSession() { finalize(); }

void MpiSession::finalize() {
  if (finalized_) return;
  finalized_ = true;
  mpi_->finalize();
}

void MpiSession::send(int to, Tag tag, const std::string& bytes) const {
  mpi_->send(to, static_cast<int>(tag), bytes.data(), static_cast<int>(bytes.size()));
}

std::optional<Message> MpiSession::tryReceive(int from) const {
  int source = 0, tag = 0, count = 0;
  if (!mpi_->probe(from, &source, &tag, &count)) return std::nullopt;
  Message m{source, static_cast<Tag>(tag), std::string(count, '\0')};
  mpi_->receive(source, tag, m.bytes.data(), count);
  return m;
}

std::string MpiSession::broadcast(const std::string& text) const {
  std::uint64_t n = text.size();
  mpi_->broadcastSize(&n);
  std::string out = rank_ == 0 ? text : std::string(n, '\0');
  mpi_->broadcastBytes(out.data(), static_cast<int>(n));
  return out;
}

bool MpiSession::anyRank(bool flag) const { return mpi_->maxOverRanks(flag ? 1 : 0) != 0; }

bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace lesplan::bench::mpi
