#!/usr/bin/env bash
# On a machine with CUDA GPUs and arflow built against a CUDA LibTorch: the data-parallel
# equivalence tests (2 processes x batch 8 = 1 x batch 16, --nproc and torchrun-style; resume across
# process counts) with --device cuda, so NCCL carries the collectives. Usage: bench/data_parallel_cuda.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
ARFLOW_TEST_DEVICE=cuda "$build/tests/test_distributed" --gtest_filter='DataParallel.TwoProcesses*:DataParallel.Resumes*'
