# Thin wrapper over CMake: `make demo` and `make test` set everything up on a fresh Debian machine.
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_TSAN ?= build-tsan
# The tests ThreadSanitizer runs: the concurrency tests (a regular expression over ctest names).
TSAN_TESTS ?= [Tt]hread
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
GENERATOR  := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")

.PHONY: deps configure build demo test test-asan test-tsan fuzz-smoke bench clean

deps:
	@sh scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/samples/pathrail/pathrail demo --out $(BUILD)/demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer.
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) $(GENERATOR) -DCMAKE_BUILD_TYPE=Debug -DPATHRAIL_SANITIZE=address,undefined
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(BUILD_ASAN) --output-on-failure -j $(JOBS)

# The concurrency tests under ThreadSanitizer.
test-tsan: deps
	cmake -S . -B $(BUILD_TSAN) $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPATHRAIL_SANITIZE=thread -DPATHRAIL_INSTALL=OFF
	cmake --build $(BUILD_TSAN) -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1 ctest --test-dir $(BUILD_TSAN) --output-on-failure -j $(JOBS) -R '$(TSAN_TESTS)'

# The libFuzzer targets (clang, ASan + UBSan), each for FUZZ_SECONDS on the seed corpus.
FUZZ_SECONDS ?= 30
fuzz-smoke: deps
	cmake -S . -B build-fuzz $(GENERATOR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DPATHRAIL_SANITIZE=address,undefined -DPATHRAIL_BUILD_FUZZ=ON -DPATHRAIL_BUILD_TESTS=OFF \
	  -DPATHRAIL_BUILD_SAMPLES=OFF -DPATHRAIL_INSTALL=OFF
	cmake --build build-fuzz -j $(JOBS) --target fuzz_rail_json
	mkdir -p build-fuzz/corpus/rail_json
	build-fuzz/tests/fuzz/fuzz_rail_json -max_total_time=$(FUZZ_SECONDS) -timeout=5 -rss_limit_mb=2048 \
	  -max_len=65536 build-fuzz/corpus/rail_json tests/fuzz/corpus/rail_json

bench: deps
	cmake -S . -B build-bench $(GENERATOR) -DCMAKE_BUILD_TYPE=Release -DPATHRAIL_BUILD_BENCH=ON -DPATHRAIL_BUILD_TESTS=OFF
	cmake --build build-bench -j $(JOBS)
	@for b in build-bench/bench/bench_*; do [ -x "$$b" ] && "$$b"; done

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_TSAN) build-bench build-fuzz
