# Thin wrapper over CMake: `make demo` and `make test` set everything up on a fresh Debian machine.
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_TSAN ?= build-tsan
# The tests ThreadSanitizer runs: the concurrency tests (a regular expression over ctest names).
TSAN_TESTS ?= [Tt]hread
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
GENERATOR  := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")

.PHONY: deps configure build demo test test-asan test-tsan fuzz-build fuzz fuzz-smoke bench clean

deps:
	@sh scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Only what the demo needs: the pathrail tool and the libraries it links (`make build` or `make test`
# builds the rest: the test suites, the other samples).
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target pathrail
	$(BUILD)/samples/pathrail/pathrail demo --out $(BUILD)/demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer.
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) $(GENERATOR) -DCMAKE_BUILD_TYPE=Debug -DPATHRAIL_SANITIZE=address,undefined
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(BUILD_ASAN) --output-on-failure -j $(JOBS)

# The concurrency tests under ThreadSanitizer: only the executables that hold them are built
# (TSAN_TARGETS; the others appear only as <target>_NOT_BUILT placeholders, which -R skips).
TSAN_TARGETS ?= test_rail test_hardening test_editing
test-tsan: deps
	cmake -S . -B $(BUILD_TSAN) $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPATHRAIL_SANITIZE=thread -DPATHRAIL_INSTALL=OFF
	cmake --build $(BUILD_TSAN) -j $(JOBS) --target $(TSAN_TARGETS)
	TSAN_OPTIONS=halt_on_error=1 ctest --test-dir $(BUILD_TSAN) --output-on-failure -j $(JOBS) -R '$(TSAN_TESTS)'

# The libFuzzer targets (tests/fuzz; clang, ASan + UBSan) in $(BUILD_FUZZ). `make fuzz` runs each for
# FUZZ_SECONDS, `make fuzz-smoke` (CI) for FUZZ_SMOKE_SECONDS; both two at a time (make -j2 over
# fuzz-run-<target>; a crash or violated property fails the run and names the reproducer in
# $(BUILD_FUZZ)/artifacts/<target>/). New corpus entries go to $(BUILD_FUZZ)/corpus/<target>; the
# checked-in seeds (tests/fuzz/corpus/) and regression inputs (tests/regress/) are read only.
BUILD_FUZZ         ?= build-fuzz
FUZZ_TARGETS       ?= rail_json gltf_import builder_numerics arc_length export_roundtrip
FUZZ_SECONDS       ?= 300
FUZZ_SMOKE_SECONDS ?= 45
FUZZ_PARALLEL      ?= 2
FUZZ_TIME          ?= $(FUZZ_SECONDS)
# Longest input per target: files for the parsers, a few hundred numbers for the numeric targets.
FUZZ_MAX_LEN_rail_json        := 65536
FUZZ_MAX_LEN_gltf_import      := 65536
FUZZ_MAX_LEN_builder_numerics := 4096
FUZZ_MAX_LEN_arc_length       := 4096
FUZZ_MAX_LEN_export_roundtrip := 4096

fuzz-build: deps
	cmake -S . -B $(BUILD_FUZZ) $(GENERATOR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DPATHRAIL_SANITIZE=address,undefined -DPATHRAIL_BUILD_FUZZ=ON -DPATHRAIL_BUILD_TESTS=OFF \
	  -DPATHRAIL_BUILD_SAMPLES=OFF -DPATHRAIL_INSTALL=OFF
	cmake --build $(BUILD_FUZZ) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))

fuzz: fuzz-build
	@$(MAKE) --no-print-directory -j $(FUZZ_PARALLEL) FUZZ_TIME=$(FUZZ_SECONDS) $(addprefix fuzz-run-,$(FUZZ_TARGETS))

FUZZ_SMOKE_TARGETS ?= $(FUZZ_TARGETS)
fuzz-smoke: fuzz-build
	@$(MAKE) --no-print-directory -j $(FUZZ_PARALLEL) FUZZ_TIME=$(FUZZ_SMOKE_SECONDS) $(addprefix fuzz-run-,$(FUZZ_SMOKE_TARGETS))

# One target for FUZZ_TIME seconds; its log is $(BUILD_FUZZ)/fuzz_<target>.log, a summary line here.
fuzz-run-%:
	@mkdir -p $(BUILD_FUZZ)/corpus/$* $(BUILD_FUZZ)/artifacts/$*
	@echo "fuzz_$*: $(FUZZ_TIME) s"
	@if $(BUILD_FUZZ)/tests/fuzz/fuzz_$* -max_total_time=$(FUZZ_TIME) -timeout=10 -rss_limit_mb=2048 \
	     -malloc_limit_mb=1024 -max_len=$(FUZZ_MAX_LEN_$*) -print_final_stats=1 \
	     -artifact_prefix=$(BUILD_FUZZ)/artifacts/$*/ $(BUILD_FUZZ)/corpus/$* tests/fuzz/corpus/$* tests/regress/$* \
	     > $(BUILD_FUZZ)/fuzz_$*.log 2>&1; then \
	  echo "fuzz_$*: ok, $$(sed -n 's/^stat::number_of_executed_units: *//p' $(BUILD_FUZZ)/fuzz_$*.log) runs," \
	       "corpus $$(ls $(BUILD_FUZZ)/corpus/$* | wc -l) new files"; \
	else \
	  tail -n 60 $(BUILD_FUZZ)/fuzz_$*.log; echo "fuzz_$*: FAILED (reproducer in $(BUILD_FUZZ)/artifacts/$*/)"; exit 1; \
	fi

bench: deps
	cmake -S . -B build-bench $(GENERATOR) -DCMAKE_BUILD_TYPE=Release -DPATHRAIL_BUILD_BENCH=ON -DPATHRAIL_BUILD_TESTS=OFF
	cmake --build build-bench -j $(JOBS)
	@for b in build-bench/bench/bench_*; do [ -x "$$b" ] && "$$b"; done

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_TSAN) build-bench $(BUILD_FUZZ)
