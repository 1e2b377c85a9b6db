// Data-parallel training on c10d (distributed.h): options from the torchrun environment, the
// process group, bucketed gradient sums, broadcasts, and the rendezvous store of the --nproc
// launcher (tools/arflow/launcher.cpp runs the processes).
#include <dlfcn.h>

#include <chrono>
#include <cstdlib>
#include <cstring>

#ifdef ARFLOW_WITH_DISTRIBUTED
#define USE_C10D_GLOO 1  // what LibTorch's own build defines: the Gloo process group's declarations
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#ifdef ARFLOW_WITH_NCCL
#define USE_C10D_NCCL 1
#include <c10/cuda/CUDAFunctions.h>
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif
#endif

#include "arflow/distributed.h"
#include "arflow/errors.h"
#include "files.h"

namespace arflow {

namespace {

[[maybe_unused]] std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

// A UserError about a value given as the option `field` (from_option) or as the environment
// variable `variable`.
[[noreturn]] void fail_value(bool from_option, const std::string& field, const std::string& variable,
                             const std::string& what) {
  if (from_option) fail_field(field, what);
  fail(variable, what);
}

// A whole-string integer, or UserError naming where it came from (fail_value).
int parse_int(const std::string& text, bool from_option, const std::string& field, const std::string& variable) {
  try {
    size_t used = 0;
    const long value = std::stol(text, &used);
    if (used == text.size() && value >= INT32_MIN && value <= INT32_MAX) return static_cast<int>(value);
  } catch (const std::exception&) {
  }
  fail_value(from_option, field, variable, "'" + text + "' is not an integer");
}

const char* env(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? value : nullptr;
}

[[maybe_unused]] std::chrono::milliseconds timeout_of(const DistributedOptions& o) {
  return std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000));
}

// What went wrong with hosting or joining a store, in a few words (c10d joins every attempt's message).
[[maybe_unused]] std::string store_error(const std::exception& e) {
  const std::string what = e.what();
  if (what.find("errno: 98") != std::string::npos || what.find("Address already in use") != std::string::npos)
    return "the port is in use";
  return first_line(what);
}

// c10d logs each socket error through glog (loaded by LibTorch) before it throws; we report the error
// once, ourselves. GLOG_minloglevel in the environment keeps its lines.
[[maybe_unused]] void quiet_c10d_logging() {
  if (env("GLOG_minloglevel")) return;
  if (auto* level = static_cast<int32_t*>(dlsym(RTLD_DEFAULT, "_ZN3fLI17FLAGS_minloglevelE"))) *level = 3;
}

[[maybe_unused]] bool is_loopback(const std::string& host) {
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1";
}

}  // namespace

DistributedOptions distributed_options(int rank, int world_size, const std::string& master, double timeout_s) {
  DistributedOptions o;
  const char* rank_env = env("RANK");
  const char* world_env = env("WORLD_SIZE");
  const bool rank_given = rank >= 0 || rank_env, world_given = world_size >= 0 || world_env;
  o.world_size = world_size >= 0 ? world_size : world_env ? parse_int(world_env, false, "", "WORLD_SIZE") : 1;
  o.rank = rank >= 0 ? rank : rank_env ? parse_int(rank_env, false, "", "RANK") : 0;
  if (o.world_size < 1)
    fail_value(world_size >= 0, "world_size", "WORLD_SIZE", "must be 1 or more, not " + std::to_string(o.world_size));
  if (world_given && o.world_size > 1 && !rank_given)
    fail("WORLD_SIZE", "is " + std::to_string(o.world_size) +
                           " but RANK is not set: every worker needs its rank "
                           "(torchrun sets both; with srun: RANK=$SLURM_PROCID WORLD_SIZE=$SLURM_NTASKS), or set rank");
  if (rank_given && !world_given) fail("RANK", "is set but WORLD_SIZE is not (or set world_size)");
  if (o.rank < 0 || o.rank >= o.world_size)
    fail_value(rank >= 0, "rank", "RANK",
               std::to_string(o.rank) + " is outside 0.." + std::to_string(o.world_size - 1) + " (WORLD_SIZE " +
                   std::to_string(o.world_size) + ")");
  o.local_rank = env("LOCAL_RANK") ? parse_int(env("LOCAL_RANK"), false, "", "LOCAL_RANK") : o.rank;
  std::string port_text;
  if (!master.empty()) {
    const auto colon = master.rfind(':');
    if (colon == std::string::npos || colon == 0) fail_field("master", "'" + master + "' is not HOST:PORT");
    o.master_addr = master.substr(0, colon);
    port_text = master.substr(colon + 1);
  } else {
    if (env("MASTER_ADDR")) o.master_addr = env("MASTER_ADDR");
    if (env("MASTER_PORT")) port_text = env("MASTER_PORT");
  }
  if (!port_text.empty()) o.master_port = parse_int(port_text, !master.empty(), "master", "MASTER_PORT");
  o.port_given = !port_text.empty();
  if (o.master_port < 1 || o.master_port > 65535)
    fail_value(!master.empty(), "master", "MASTER_PORT",
               "port " + std::to_string(o.master_port) + " is outside 1..65535");
  if (!(timeout_s > 0) || timeout_s > 86400) fail_field("dist_timeout", "must be in (0, 86400] seconds");
  o.timeout_s = timeout_s;
  o.agent_store = env("ARFLOW_AGENT_STORE") != nullptr;
  o.launched = env("ARFLOW_LAUNCHED") != nullptr;
  return o;
}

#ifdef ARFLOW_WITH_DISTRIBUTED

// ---------------------------------------------------------------- the process group

struct Communicator::Impl {
  DistributedOptions options;
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroup> group;
  std::string backend;
  torch::Device backend_device = torch::kCPU;  // where the backend's tensors live: CPU (Gloo) or this rank's GPU (NCCL)

  [[noreturn]] void lost(const std::exception& e) const {
    throw ExitWith(options.launched ? kPeerLostExit : 1,
                   options.launched
                       ? ""
                       : "rank " + std::to_string(options.rank) + " of " + std::to_string(options.world_size) +
                             ": a collective failed: a peer died, is unreachable or took longer than "
                             "dist_timeout (" +
                             first_line(e.what()) + ")");
  }
  // Runs a collective on `tensor` in place.
  template <class Launch>
  void collective(torch::Tensor& tensor, Launch launch) {
    const bool staged = tensor.device() != backend_device;  // e.g. CUDA gradients through Gloo, a CPU flag through NCCL
    torch::Tensor work_on = staged ? tensor.to(backend_device) : tensor;
    try {
      std::vector<torch::Tensor> tensors{work_on};
      launch(tensors)->wait();
    } catch (const std::exception& e) {
      lost(e);
    }
    if (staged) tensor.copy_(work_on);
  }
};

Communicator::Communicator(const DistributedOptions& o, const torch::Device& device) : impl_(std::make_unique<Impl>()) {
  impl_->options = o;
  const std::string where = o.master_addr + ":" + std::to_string(o.master_port);
  c10d::TCPStoreOptions so;
  so.port = static_cast<uint16_t>(o.master_port);
  so.isServer = o.rank == 0 && !o.agent_store;
  so.numWorkers = o.agent_store ? c10::nullopt : c10::optional<size_t>(o.world_size);
  so.waitWorkers = !o.agent_store;
  so.timeout = timeout_of(o);
  quiet_c10d_logging();
  try {
    impl_->store =
        c10::make_intrusive<c10d::PrefixStore>("arflow", c10::make_intrusive<c10d::TCPStore>(o.master_addr, so));
  } catch (const std::exception& e) {
    const std::string what = store_error(e);
    if (so.isServer && what.find("imed out") == std::string::npos)
      fail("MASTER_PORT",
           "rank 0 cannot host the rendezvous at " + where + ": " + what + " (pick another MASTER_PORT)");
    fail("rendezvous at " + where, "not every worker arrived within " + std::to_string(int(o.timeout_s)) +
                                       " s (dist_timeout; " + std::to_string(o.world_size) + " expected: " + what +
                                       ")");
  }
  try {
#ifdef ARFLOW_WITH_NCCL
    if (device.is_cuda()) {
      auto options = c10d::ProcessGroupNCCL::Options::create();
      options->timeout = timeout_of(o);
      c10::cuda::set_device(o.local_rank);
      impl_->group = c10::make_intrusive<c10d::ProcessGroupNCCL>(impl_->store, o.rank, o.world_size, options);
      impl_->backend_device = torch::Device(torch::kCUDA, o.local_rank);
      impl_->backend = "nccl";
      return;
    }
#endif
    auto options = c10d::ProcessGroupGloo::Options::create(timeout_of(o));
    // Loopback rendezvous: every rank on this machine; else the interface GLOO_SOCKET_IFNAME names or
    // the one this host name resolves to.
    if (env("GLOO_SOCKET_IFNAME"))
      options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(env("GLOO_SOCKET_IFNAME")));
    else if (is_loopback(o.master_addr))
      options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    else
      options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, o.rank, o.world_size, options);
    impl_->backend = device.is_cuda() ? "gloo (CUDA tensors through host memory: this LibTorch has no NCCL)" : "gloo";
  } catch (const std::exception& e) {
    fail("rendezvous at " + where, "the " + std::to_string(o.world_size) + " workers did not connect within " +
                                       std::to_string(int(o.timeout_s)) + " s (dist_timeout): " + first_line(e.what()));
  }
}

Communicator::~Communicator() = default;
int Communicator::rank() const { return impl_->options.rank; }
int Communicator::world_size() const { return impl_->options.world_size; }
const std::string& Communicator::backend() const { return impl_->backend; }

void Communicator::sum(torch::Tensor& tensor) {
  impl_->collective(tensor, [&](std::vector<torch::Tensor>& t) { return impl_->group->allreduce(t); });
}

void Communicator::broadcast(torch::Tensor& tensor, int root) {
  c10d::BroadcastOptions options;
  options.rootRank = root;
  impl_->collective(tensor, [&](std::vector<torch::Tensor>& t) { return impl_->group->broadcast(t, options); });
}

#else  // built without c10d (ARFLOW_WITH_DISTRIBUTED=OFF)

struct Communicator::Impl {
  DistributedOptions options;
  std::string backend;
};
Communicator::Communicator(const DistributedOptions&, const torch::Device&) {
  fail("WORLD_SIZE",
       "this arflow was built without distributed training (ARFLOW_WITH_DISTRIBUTED=OFF: no gloo headers)");
}
Communicator::~Communicator() = default;
int Communicator::rank() const { return impl_->options.rank; }
int Communicator::world_size() const { return impl_->options.world_size; }
const std::string& Communicator::backend() const { return impl_->backend; }
void Communicator::sum(torch::Tensor&) {}
void Communicator::broadcast(torch::Tensor&, int) {}

#endif

// ---------------------------------------------------------------- gradients and broadcasts

GradientSum::GradientSum(std::vector<torch::Tensor> parameters, int64_t bucket_bytes)
    : parameters_(std::move(parameters)) {
  int64_t bytes = 0;
  for (size_t i = 0; i < parameters_.size(); ++i) {
    const auto& p = parameters_[i];
    const int64_t size = p.numel() * static_cast<int64_t>(p.element_size());
    if (buckets_.empty() || bytes + size > bucket_bytes ||
        p.scalar_type() != parameters_[buckets_.back()[0]].scalar_type()) {
      buckets_.emplace_back();
      bytes = 0;
    }
    buckets_.back().push_back(i);
    bytes += size;
  }
}

void GradientSum::run(Communicator& communicator, torch::Tensor& extras) {
  const int64_t K = extras.numel(), P = static_cast<int64_t>(parameters_.size());
  auto small = torch::zeros({K + P}, torch::kFloat64);  // extras, then "has a gradient" per parameter
  small.narrow(0, 0, K).copy_(extras.reshape({K}));
  auto has = small.accessor<double, 1>();
  for (int64_t i = 0; i < P; ++i) has[K + i] = parameters_[i].grad().defined() ? 1 : 0;
  const auto start = std::chrono::steady_clock::now();
  communicator.sum(small);
  const auto synced = std::chrono::steady_clock::now();
  for (const auto& bucket : buckets_) {
    std::vector<torch::Tensor> flat;
    for (size_t i : bucket) {
      const auto& p = parameters_[i];
      flat.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}, p.options()));
    }
    auto summed = torch::cat(flat);
    communicator.sum(summed);
    int64_t offset = 0;
    for (size_t i : bucket) {
      auto& p = parameters_[i];
      const int64_t n = p.numel();
      if (small[K + static_cast<int64_t>(i)].item<double>() > 0) {
        if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
        p.mutable_grad().view({-1}).copy_(summed.narrow(0, offset, n));
      }
      offset += n;
    }
  }
  extras.copy_(small.narrow(0, 0, K).reshape(extras.sizes()));
  wait_seconds_ = std::chrono::duration<double>(synced - start).count();
  transfer_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - synced).count();
}

void broadcast_module(Communicator& communicator, torch::nn::Module& module, int root) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> tensors = module.parameters();
  for (const auto& b : module.buffers()) tensors.push_back(b);
  std::map<c10::ScalarType, std::vector<torch::Tensor>> by_type;
  for (const auto& t : tensors) by_type[t.scalar_type()].push_back(t);
  for (auto& [type, group] : by_type) {
    std::vector<torch::Tensor> flat;
    for (const auto& t : group) flat.push_back(t.reshape({-1}));
    auto all = torch::cat(flat);
    communicator.broadcast(all, root);
    int64_t offset = 0;
    for (auto& t : group) {
      t.view({-1}).copy_(all.narrow(0, offset, t.numel()));
      offset += t.numel();
    }
  }
}

void broadcast_file(Communicator& communicator, const std::string& path, const std::string& copy, int root) {
  const bool is_root = communicator.rank() == root;
  std::string bytes = is_root ? read_file_bytes(path) : std::string();
  auto size = torch::tensor({static_cast<int64_t>(bytes.size())}, torch::kLong);
  communicator.broadcast(size, root);
  auto data = torch::empty({size.item<int64_t>()}, torch::kUInt8);
  if (is_root) std::memcpy(data.data_ptr(), bytes.data(), bytes.size());
  communicator.broadcast(data, root);
  if (!is_root) write_file_atomic(copy, std::string(static_cast<const char*>(data.data_ptr()), data.numel()));
}

#ifdef ARFLOW_WITH_DISTRIBUTED

// ---------------------------------------------------------------- the launcher's rendezvous

struct RendezvousHost::Impl {
  c10::intrusive_ptr<c10d::TCPStore> store;
};

RendezvousHost::RendezvousHost(const DistributedOptions& options) : impl_(std::make_unique<Impl>()) {
  // The store lives in the launcher, as torchrun's agent's: every worker (rank 0 too) is its
  // client, and the port is the OS's choice unless MASTER_PORT (or --master) names one.
  c10d::TCPStoreOptions so;
  so.port = options.port_given ? static_cast<uint16_t>(options.master_port) : 0;
  so.isServer = true;
  so.waitWorkers = false;
  so.timeout = timeout_of(options);
  quiet_c10d_logging();
  try {
    impl_->store = c10::make_intrusive<c10d::TCPStore>("127.0.0.1", so);
  } catch (const std::exception& e) {
    fail("MASTER_PORT", "cannot host the rendezvous on port " + std::to_string(so.port) + ": " + store_error(e) +
                            " (pick another MASTER_PORT, or leave it unset for a free one)");
  }
}

int RendezvousHost::port() const { return impl_->store->getPort(); }

#else

struct RendezvousHost::Impl {};

RendezvousHost::RendezvousHost(const DistributedOptions&) {
  fail_field("nproc",
             "this arflow was built without distributed training (ARFLOW_WITH_DISTRIBUTED=OFF: no gloo headers)");
}

int RendezvousHost::port() const { return 0; }

#endif

RendezvousHost::~RendezvousHost() = default;

}  // namespace arflow
