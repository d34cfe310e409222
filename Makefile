# Thin wrapper: the build is CMake, the tests are ctest. See README.md.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_CXX ?= clang++-14

.PHONY: all deps configure build demo test test-slow crosscheck bench bench-clumps bench-straw bench-opener sanitize fuzz fuzz-build format tidy clean

all: build

deps:
	@if [ "$$(id -u)" -eq 0 ]; then scripts/install-deps; else scripts/install-deps || true; fi

# The stamp is the generated Makefile, not CMakeCache.txt: a configure that failed (say, before the
# packages were installed) leaves a cache but no Makefile, and is then simply run again.
$(BUILD)/Makefile:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/Makefile

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/bin/clod demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE "slow|^crosscheck$$"

test-slow: build
	ctest --test-dir $(BUILD) --output-on-failure -L slow

# The long cross-checks with LIGGGHTS 3.8 (label crosscheck; the short ones run in `make test`),
# then their results table (docs/crosscheck.md).
crosscheck: build
	scripts/crosscheck $(BUILD)

bench: build
	scripts/bench-workload $(BUILD)/bin/clod

bench-straw: build
	scripts/bench-straw $(BUILD)/bin/clod

# BASELINE=path/to/other/clod (a build of an earlier revision) adds its reference-workload runs,
# interleaved, and prints this build's rate over that one's.
bench-clumps: build
	THREADS=1 scripts/bench-clumps $(BUILD)/bin/clod $(BASELINE)
	THREADS=2 scripts/bench-clumps $(BUILD)/bin/clod $(BASELINE)

bench-opener: build
	scripts/bench-opener $(BUILD)/bin/clod

# clod beside LIGGGHTS 3.8 on 1 and 2 cores, interleaved (docs/crosscheck.md "Speed"); BASELINE as above.
.PHONY: bench-liggghts
bench-liggghts: build
	scripts/bench-liggghts $(BUILD)/bin/clod $(BASELINE)

# The default suite (-LE slow) under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build
# folder; any report fails its test. Time limits are scaled in tests/CMakeLists.txt. docs/robustness.md.
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLOD_SANITIZE=ON -DCLOD_BUILD_BENCH=OFF
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) -LE "slow|^crosscheck$$"

# libFuzzer targets of fuzz/ (clang), each run FUZZ_SECONDS on a corpus seeded from the repository's
# own scenarios, meshes and tables (fuzz/make-corpus). Findings land in $(FUZZ_BUILD)/findings/.
fuzz-build: deps
	@command -v $(FUZZ_CXX) >/dev/null || { echo "make fuzz needs $(FUZZ_CXX) and libFuzzer:" \
	  "apt-get install -y clang-14 libclang-rt-14-dev libomp-14-dev"; exit 1; }
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DCLOD_FUZZ=ON -DCLOD_BUILD_TESTS=OFF -DCLOD_BUILD_BENCH=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target clod_fuzz

fuzz: fuzz-build
	fuzz/run-fuzzers $(FUZZ_BUILD) $(FUZZ_SECONDS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

tidy: configure
	clang-tidy -p $(BUILD) --quiet $$(git ls-files 'src/*.cpp')

clean:
	rm -rf $(BUILD)
