// consumer RUN: loads the run, generates the reaction to a standing actor (the pelvis 1 m up,
// every joint at rest) with the library's default options, and prints the reaction's shape and
// whether it is finite: "reaction [T,56,3] finite".
#include <cstdio>

#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/skeleton.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer RUN\n");
    return 2;
  }
  try {
    const auto model = arflow::load_model(argv[1]);
    auto actor = torch::zeros({30, arflow::kNumRows, 3});  // [T,56,3] axis-angle, translation row last
    actor.select(1, arflow::kNumRows - 1).select(1, 1).fill_(1.0);
    const auto reaction = arflow::generate_partner(*model, actor, 1, arflow::GenerateOptions{})[0];  // [T,56,3]
    std::printf("reaction [%lld,%lld,%lld] %s\n", static_cast<long long>(reaction.size(0)),
                static_cast<long long>(reaction.size(1)), static_cast<long long>(reaction.size(2)),
                torch::isfinite(reaction).all().item<bool>() ? "finite" : "not finite");
    return 0;
  } catch (const arflow::UserError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
