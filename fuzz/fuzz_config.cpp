// A run's config.json, edited by hand: parsed as JSON, then config_from_json's overlay and checks.
#include <nlohmann/json.hpp>

#include "arflow/config.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return arflow::fuzz::guarded([&] {
    auto j = nlohmann::json::parse(data, data + size, nullptr, false);
    if (j.is_discarded()) return;  // read_config_file reports this as a UserError
    arflow::config_from_json(j, "fuzz/config.json");
  });
}
