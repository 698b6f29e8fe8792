# Thin wrapper over CMake/CTest. Every target installs missing Debian
# packages first (scripts/install-deps).
BUILD      ?= build
ASAN_BUILD ?= build-asan
WEB_BUILD  ?= build-web
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps build test unit-test sanitize demo bench target-bench \
        target-size fuzz soak web web-test clean

all: build

deps:
	@scripts/install-deps

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)

# Every test: the normal build, the whole suite again under ASan+UBSan, then
# each libFuzzer harness for a short smoke run from its seeds, then the
# browser build in headless Chromium.
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)
	@$(MAKE) --no-print-directory sanitize
	@scripts/fuzz --smoke
	@$(MAKE) --no-print-directory web-test

# The browser build: $(WEB_BUILD)/index.html, raymite.js, raymite.wasm and
# examples/ (a static site; python3 -m http.server -d $(WEB_BUILD) serves it).
web: deps
	@scripts/web-build $(WEB_BUILD)

# The browser build in headless Chromium against the native headless run.
web-test: web build
	python3 tests/web/browser_test.py $(WEB_BUILD) $(BUILD)/src/cli/raymite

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
