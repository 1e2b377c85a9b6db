// The query of a `arflow serve` /stream URL (session_options, serve.h): any bytes give options or
// a UserError, and what comes back is in range.
#include <cstdlib>
#include <string>

#include "arflow/serve.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  arflow::fuzz::guarded([&] {
    const auto o = arflow::session_options(std::string(reinterpret_cast<const char*>(data), size), {});
    const auto& g = o.generate.guidance;
    if (o.generate.steps < 1 || o.generate.steps > 1000 || !(g.beta >= 0 && g.beta <= 1) || o.context < 0 || o.fade < 0)
      std::abort();  // a value out of its range got through
  });
  return 0;
}
