#pragma once
// `arflow ... --nproc N`: the process supervisor of data-parallel training on one machine. The
// library's side (the rendezvous store, the workers' process group) is arflow/distributed.h.
#include <string>
#include <vector>

#include "arflow/distributed.h"

namespace arflow::cli {

// Hosts the rendezvous store, starts N copies of this binary (`arguments` is its argv without
// --nproc) with RANK / WORLD_SIZE / LOCAL_RANK / MASTER_ADDR / MASTER_PORT set, and waits. When a
// worker fails or dies the others are stopped (SIGTERM, then SIGKILL after the grace period) and
// one line says which; Ctrl-C reaches every worker (rank 0 saves). Returns the exit code: 0 when
// every worker succeeded, else the first failure's (a signal: 1).
int launch_workers(int nproc, const std::vector<std::string>& arguments, const DistributedOptions& options);

}  // namespace arflow::cli
