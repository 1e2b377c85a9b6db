#pragma once
// Data-parallel training on PyTorch's distributed engine (c10d): where a worker stands (torchrun's
// conventions), the rendezvous through a TCPStore, Gloo (CPU) or NCCL (CUDA) collectives, the
// bucketed gradient sum, and the launcher of `arflow train --nproc N`. The c10d headers are seen
// by src/train/distributed.cpp alone. See docs/training.md.
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace arflow {

// One worker's place in the job.
struct DistributedOptions {
  int rank = 0;
  int world_size = 1;  // 1 = not distributed
  int local_rank = 0;
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;
  bool port_given = false;   // MASTER_PORT or --master named it (else --nproc lets the OS pick a free one)
  double timeout_s = 300;    // rendezvous (every peer must arrive) and every collective
  bool agent_store = false;  // the launcher hosts the store: rank 0 connects to it as a client
  bool launched = false;     // started by --nproc: the launcher reports a lost peer, once
  bool active() const { return world_size > 1; }
};

// The torchrun environment (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT; ARFLOW_AGENT_STORE
// and ARFLOW_LAUNCHED from the launcher), overridden by flags where given: rank / world_size < 0
// and master "" mean "from the environment"; master is "HOST:PORT". UserError for WORLD_SIZE
// without RANK (or the reverse), a rank outside [0, world size), a bad port or timeout.
DistributedOptions distributed_options(int rank, int world_size, const std::string& master, double timeout_s);

// A joined process group. Every call is collective: every rank makes it, in the same order.
// A lost peer or a timeout throws ExitWith (errors.h): the message names the rank, and is empty in a
// launched worker (the launcher reports it).
class Communicator {
 public:
  // Rendezvous at master_addr:master_port (rank 0 hosts the store unless agent_store), then the
  // backend: NCCL for CUDA tensors where this LibTorch has it, otherwise Gloo (CUDA tensors staged
  // through host memory). UserError for an address in use, a peer that does not arrive in time.
  Communicator(const DistributedOptions& options, const torch::Device& device);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;
  int rank() const;
  int world_size() const;
  const std::string& backend() const;  // "gloo", "nccl", "gloo (CUDA tensors through host memory)"
  // In place: the sum over ranks. One collective per call; the same shape and dtype on every rank.
  void sum(torch::Tensor& tensor);
  // In place: root's values on every rank.
  void broadcast(torch::Tensor& tensor, int root = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Sums the gradients of `parameters` over the ranks in flat buckets of at most bucket_bytes (one
// collective per bucket, as DDP's 25 MB buckets), together with `extras` [K] float64 (losses,
// flags) in one more small collective. A gradient that is undefined on every rank stays undefined
// (AdamW skips it, as in one process); undefined on some ranks only, it counts as 0 there.
class GradientSum {
 public:
  explicit GradientSum(std::vector<torch::Tensor> parameters, int64_t bucket_bytes = 25 << 20);
  void run(Communicator& communicator, torch::Tensor& extras);
  int64_t buckets() const { return static_cast<int64_t>(buckets_.size()); }
  // Seconds of the last run: waiting in the small collective (the slowest rank's lag: it goes
  // first, so it is also the sync point), then summing the buckets (the transfer itself).
  double last_wait_seconds() const { return wait_seconds_; }
  double last_transfer_seconds() const { return transfer_seconds_; }

 private:
  double wait_seconds_ = 0, transfer_seconds_ = 0;
  std::vector<torch::Tensor> parameters_;
  std::vector<std::vector<size_t>> buckets_;  // parameter indices per bucket
};

// Root's parameters and buffers on every rank (one collective per dtype).
void broadcast_module(Communicator& communicator, torch::nn::Module& module, int root = 0);
// Root's file `path` copied to `copy` on every other rank (root's own is not touched): the
// checkpoint a resume starts from, for ranks that cannot see root's run folder.
void broadcast_file(Communicator& communicator, const std::string& path, const std::string& copy, int root = 0);

// The exit code of a launched worker whose collective failed (a peer died, hung or is unreachable):
// the launcher (tools/arflow/launcher.cpp) reports the peer that caused it, not this consequence.
constexpr int kPeerLostExit = 3;

// The rendezvous store of `arflow ... --nproc N`, hosted by the launcher on 127.0.0.1 while it
// lives, as torchrun's agent hosts it: every worker (rank 0 too) is its client. The port is the
// OS's choice unless the options name one (MASTER_PORT, --master). UserError "MASTER_PORT: ..."
// when it cannot be hosted, "nproc: ..." in a build without c10d.
class RendezvousHost {
 public:
  explicit RendezvousHost(const DistributedOptions& options);
  ~RendezvousHost();
  RendezvousHost(const RendezvousHost&) = delete;
  RendezvousHost& operator=(const RendezvousHost&) = delete;
  int port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace arflow
