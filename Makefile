# arflow: make demo | make test | make build | make bench | make fuzz | make web   (see README.md)
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: deps configure build test demo bench fuzz web clean
FUZZ_SECONDS ?= 60

deps:
	@scripts/setup-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure --no-tests=error -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD_DIR)

bench: build
	@scripts/bench.sh $(BUILD_DIR)

# libFuzzer harnesses of every reader (clang, ASan + UBSan, build-fuzz/), FUZZ_SECONDS each.
fuzz: deps
	@scripts/fuzz.sh $(FUZZ_SECONDS)

# Rebuild the viewer bundle (web/dist/viewer.bundle.js, checked in) after editing web/src/.
web: deps
	@cd web && node build.mjs && echo "web/dist/viewer.bundle.js rebuilt: commit it"

clean:
	rm -rf $(BUILD_DIR)
