#include "arflow/checkpoint.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "arflow/errors.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "files.h"

namespace arflow {

torch::Device parse_device(const std::string& device) {
  if (device == "cpu") return torch::kCPU;
  if (device == "cuda") {
    if (!torch::cuda::is_available())
      fail_field("device", "cuda requested but this LibTorch has no usable CUDA device");
    return torch::kCUDA;
  }
  fail_field("device", "unknown device '" + device + "' (cpu or cuda)");
}

namespace {
torch::Tensor string_tensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())}, torch::kUInt8).clone();
}
std::string tensor_string(const torch::Tensor& t) {
  auto c = t.contiguous();
  return std::string(static_cast<const char*>(c.data_ptr()), c.numel());
}
}  // namespace

void save_checkpoint(const std::string& path, const Config& config, const std::vector<NamedModule>& modules,
                     torch::optim::Optimizer* optimizer, const FeatureStats& stats, int64_t step) {
  torch::serialize::OutputArchive archive;
  for (const auto& m : modules) {
    torch::serialize::OutputArchive part;
    m.module->save(part);
    archive.write(m.name, part);
  }
  if (optimizer) {
    torch::serialize::OutputArchive optim;
    optimizer->save(optim);
    archive.write("optimizer", optim);
  }
  archive.write("step", torch::tensor(step));
  archive.write("rng", torch::globalContext().defaultGenerator(torch::kCPU).get_state());
  archive.write("mean", stats.mean);
  archive.write("std", stats.std);
  archive.write("architecture", string_tensor(architecture_of(config).dump()));
  AtomicOutput out(path);
  // Through our checked writes: LibTorch's own file writer throws from its destructor on a full
  // disk (std::terminate). Reporting every byte as written keeps its zip writer going; commit()
  // then reports the first failed write and the previous checkpoint stays.
  archive.save_to([&out](const void* data, size_t size) {
    out.append(data, size);
    return size;
  });
  out.commit();
}

namespace {

// Every tensor of `module` as the config built it: name -> (shape, dtype).
std::map<std::string, std::pair<std::vector<int64_t>, c10::ScalarType>> tensor_layout(const torch::nn::Module& module) {
  std::map<std::string, std::pair<std::vector<int64_t>, c10::ScalarType>> layout;
  for (const auto& p : module.named_parameters()) layout[p.key()] = {p.value().sizes().vec(), p.value().scalar_type()};
  for (const auto& b : module.named_buffers()) layout[b.key()] = {b.value().sizes().vec(), b.value().scalar_type()};
  return layout;
}

// module.load(part), then each tensor checked against the shape and dtype the config gave it:
// LibTorch's load takes the file's tensors as they are, and the fused one-token pass sizes its
// buffers from the config but writes by the weights' shapes (a crafted file corrupted the heap).
// On a mismatch the module is put back as it was and the file is a UserError.
void load_checked(torch::nn::Module& module, torch::serialize::InputArchive& part, const std::string& what) {
  const auto expected = tensor_layout(module);
  std::vector<torch::Tensor> before;
  for (const auto& t : module.parameters()) before.push_back(t.detach().clone());
  module.load(part);
  const auto loaded = tensor_layout(module);
  for (const auto& [name, layout] : expected) {
    const auto found = loaded.find(name);
    if (found != loaded.end() && found->second == layout) continue;
    torch::NoGradGuard no_grad;
    auto params = module.parameters();
    for (size_t i = 0; i < params.size(); ++i) params[i].set_(before[i]);
    fail(what, "tensor '" + name + "' is " +
                   (found == loaded.end() ? std::string("missing") : c10::str(c10::IntArrayRef(found->second.first))) +
                   " where the run's config.json makes it " + c10::str(c10::IntArrayRef(layout.first)) +
                   " float: a corrupt or crafted checkpoint");
  }
}

}  // namespace

CheckpointInfo load_checkpoint(const std::string& path, const Config& config, const std::vector<NamedModule>& modules,
                               torch::optim::Optimizer* optimizer, bool restore_rng) {
  require_readable(path);
#ifdef ARFLOW_WITH_NPZ
  const std::string damage = zip_integrity_error(path);
  if (!damage.empty()) fail(path, "not an arflow checkpoint (" + damage + ")");
#endif
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    fail(path, "not an arflow checkpoint (" + std::string(e.what_without_backtrace()).substr(0, 120) + ")");
  } catch (const std::exception& e) {  // torch::jit::ErrorReport from a corrupt archive (found by fuzz_checkpoint)
    fail(path, "not an arflow checkpoint (" + std::string(e.what()).substr(0, 120) + ")");
  }
  try {
    torch::Tensor arch;
    archive.read("architecture", arch);
    const auto saved = nlohmann::json::parse(tensor_string(arch));
    if (saved != architecture_of(config))
      fail(path, "was trained with a different model config: " + saved.dump() + " vs config.json " +
                     architecture_of(config).dump());
    CheckpointInfo info;
    for (const auto& m : modules) {
      torch::serialize::InputArchive part;
      if (!archive.try_read(m.name, part)) {
        if (m.required) fail(path, "has no '" + m.name + "' weights");
        continue;
      }
      load_checked(*m.module, part, path + " '" + m.name + "'");
      info.loaded.push_back(m.name);
    }
    if (optimizer) {
      torch::serialize::InputArchive optim;
      archive.read("optimizer", optim);
      optimizer->load(optim);
    }
    torch::Tensor step, rng;
    archive.read("step", step);
    archive.read("mean", info.stats.mean);
    archive.read("std", info.stats.std);
    if (restore_rng) {
      archive.read("rng", rng);
      at::Generator generator = torch::globalContext().defaultGenerator(torch::kCPU);  // shares the state
      generator.set_state(rng);
    }
    info.step = step.item<int64_t>();
    auto statistic = [](const torch::Tensor& x) {  // [336] finite: normalise() relies on it
      return x.defined() && x.dim() == 1 && x.size(0) == kFeatureDim && x.is_floating_point() &&
             torch::isfinite(x).all().item<bool>();
    };
    if (!statistic(info.stats.mean) || !statistic(info.stats.std) || !(info.stats.std > 0).all().item<bool>() ||
        info.step < 0)
      fail(path, "corrupt checkpoint (feature statistics or step out of range)");
    return info;
  } catch (const UserError&) {
    throw;
  } catch (const c10::Error& e) {
    fail(path, "corrupt or incompatible checkpoint (" + std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  } catch (const nlohmann::json::exception& e) {
    fail(path, "corrupt checkpoint (architecture record unreadable)");
  } catch (const std::exception& e) {
    fail(path, "corrupt checkpoint (" + std::string(e.what()).substr(0, 160) + ")");
  }
}

Config read_run_config(const std::string& dir) { return read_config_file(dir + "/config.json"); }

}  // namespace arflow
