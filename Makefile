# Thin wrapper over CMake/CTest. Every target installs missing Debian
# packages first (scripts/install-deps).
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps build test unit-test sanitize demo bench target-bench \
        target-size fuzz soak clean

all: build

deps:
	@scripts/install-deps

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)

# Every test: the normal build, the whole suite again under ASan+UBSan, then
# each libFuzzer harness for a short smoke run from its seeds.
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)
	@$(MAKE) --no-print-directory sanitize
	@scripts/fuzz --smoke

sanitize: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DRAYMITE_SANITIZE=ON >/dev/null
	@cmake --build $(ASAN_BUILD) -j$(JOBS)
	ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS) -LE no-sanitize

demo: build
	@scripts/demo $(BUILD)

bench: build
	@scripts/bench $(BUILD)

target-bench: deps
	@scripts/target-bench

target-size: deps
	@scripts/target-size

fuzz: deps
	@scripts/fuzz $(FUZZ_SECONDS)

soak: build
	@scripts/soak $(BUILD)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) build-*
