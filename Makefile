# arflow: make demo | make test | make build | make bench | make fuzz | make test-asan | make test-tsan | make web | make format   (see README.md)
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: deps configure build test test-asan test-tsan demo bench fuzz web format check-format clean
FUZZ_SECONDS ?= 60

deps:
	@scripts/setup-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# tests/ctest_cost_data.txt: each test's time in a full run, so that a fresh build folder starts the
# longest tests first (ctest's own cost file, kept from then on) and no core waits on a long test
# started last. Refresh it by copying $(BUILD_DIR)/Testing/Temporary/CTestCostData.txt.
test: build
	@mkdir -p $(BUILD_DIR)/Testing/Temporary
	@[ -f $(BUILD_DIR)/Testing/Temporary/CTestCostData.txt ] || cp tests/ctest_cost_data.txt $(BUILD_DIR)/Testing/Temporary/CTestCostData.txt
	cd $(BUILD_DIR) && ctest --output-on-failure --no-tests=error -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD_DIR)

bench: build
	@scripts/bench.sh $(BUILD_DIR)

# libFuzzer harnesses of every reader (clang, ASan + UBSan, build-fuzz/), FUZZ_SECONDS each.
fuzz: deps
	@scripts/fuzz.sh $(FUZZ_SECONDS)

# The whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (gcc), in its own build
# folder; the arflow binary the tests run is instrumented too. docs/reliability.md has the time.
# Suppressions: fuzz/lsan.supp and fuzz/asan.supp (shared with make fuzz; only inside libhdf5), each
# with its reason; UBSan needs none.
# allocator_may_return_null: HDF5 mallocs what a corrupt header says and handles the null
# (FuzzRegressions replays such a file); an absurd allocation of ours would fail as a bad_alloc or
# c10::Error, as it does without ASan, and the tests would see it.
ASAN_DIR ?= build-asan
test-asan: deps
	@cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DARFLOW_BUILD_BENCH=OFF -DARFLOW_TEST_TIMEOUT=900 \
	  -DARFLOW_SANITIZE=ON -DARFLOW_WITH_PYTHON=OFF > /dev/null
	@cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:allocator_may_return_null=1:suppressions=$(CURDIR)/fuzz/asan.supp \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure --no-tests=error -j $(JOBS)

# The tests of the threads that share a session, a model or a server (the server's network, compute
# and parser threads; the streaming engine's batches) with ThreadSanitizer (gcc), in
# its own build folder. LibTorch is not instrumented: one intra-op thread (OMP_NUM_THREADS=1), so
# its own pool makes no reports that are not ours. The Python module is not built (a TSan module needs
# libtsan preloaded into python3); the serve tests drive the instrumented binary. docs/reliability.md
# has the record.
TSAN_DIR ?= build-tsan
test-tsan: deps
	@cmake -S . -B $(TSAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DARFLOW_BUILD_BENCH=OFF -DARFLOW_TEST_TIMEOUT=900 \
	  -DARFLOW_TSAN=ON -DARFLOW_WITH_PYTHON=OFF > /dev/null
	@cmake --build $(TSAN_DIR) -j $(JOBS) --target arflow_cli test_stream
	cd $(TSAN_DIR) && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 OMP_NUM_THREADS=1 \
	  ctest --output-on-failure --no-tests=error -j $(JOBS) -R "^(Serve\.|Stream\.PushBatch)"

# Rebuild the viewer bundle (web/dist/viewer.bundle.js, checked in) after editing web/src/.
web: deps
	@cd web && node build.mjs && echo "web/dist/viewer.bundle.js rebuilt: commit it"

# The C++ style of .clang-format: `make format` rewrites the files, `make check-format` (CI) checks them.
format: deps
	@scripts/check-format.sh --fix

check-format: deps
	@scripts/check-format.sh

clean:
	rm -rf $(BUILD_DIR)
