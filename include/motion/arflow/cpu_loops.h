#pragma once
// When a computation takes its plain loops instead of LibTorch ops: FK, the rotation conversions,
// penetration_frames and RE-GUID's gradient each have both, and the loops win on few frames (a
// stream step's), where each small op costs more than its arithmetic.
#include <initializer_list>

#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

// Whether `tensors` (the first one counted) take the loops: every one on the CPU and of one dtype,
// float32 or float64; at most kMostFramesInLoops frames of `numbers_per_frame` numbers in the
// first; and, for loops without a backward (`loops_have_no_backward`), no gradient wanted
// through any of them.
bool takes_cpu_loops(std::initializer_list<torch::Tensor> tensors, int64_t numbers_per_frame,
                     bool loops_have_no_backward);

}  // namespace arflow
