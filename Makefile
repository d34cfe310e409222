# Thin wrapper: the build is CMake, the tests are ctest. See README.md.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build demo test test-slow bench bench-straw format tidy clean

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
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE slow

test-slow: build
	ctest --test-dir $(BUILD) --output-on-failure -L slow

bench: build
	scripts/bench-workload $(BUILD)/bin/clod

bench-straw: build
	scripts/bench-straw $(BUILD)/bin/clod

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

tidy: configure
	clang-tidy -p $(BUILD) --quiet $$(git ls-files 'src/*.cpp')

clean:
	rm -rf $(BUILD)
