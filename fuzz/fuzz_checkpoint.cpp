// A checkpoint (model.pt) from elsewhere, loaded as `arflow sample` does, into the network of the
// seed's own micro config (corpus/checkpoint/micro.pt: 1 layer, d 8), so that valid inputs reach
// the tensor copies and not only the config comparison.
#include <nlohmann/json.hpp>

#include "arflow/checkpoint.h"
#include "arflow/model.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const arflow::Config config = arflow::config_from_json(
      nlohmann::json::parse(R"({"model": {"layers": 1, "d_model": 8, "heads": 1, "ff": 8, "max_frames": 8},
                                "train": {"ema": 0, "clip_frames": 3, "batch": 2, "steps": 1}})"),
      "micro config");
  static arflow::ARFlowNet net(config.model);
  const auto path = arflow::fuzz::as_file(data, size, ".pt");
  return arflow::fuzz::guarded([&] {
    arflow::load_checkpoint(path, config, {{"model", net.ptr().get()}}, nullptr, false);
  });
}
