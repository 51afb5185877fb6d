# mapfkc: the README's two commands, `make demo` and `make test`, and the
# targets they stand on. Everything is built with CMake; dependencies come
# from Debian's packages and are installed only when missing.

BUILD       ?= build
BUILD_TYPE  ?= Release
JOBS        ?= 2
OUT         ?= out
FUZZ_SECONDS ?= 60

# What the `mapfkc` binary and its drawing module are built from (make demo).
DEMO_DEPS := g++ cmake pkg-config make libopencv-dev libosmesa6-dev nlohmann-json3-dev \
        libcli11-dev libyaml-cpp-dev libpugixml-dev
# What only the tests add: doctest, ffprobe (ffmpeg), the browser test's
# chromium, xmllint (libxml2-utils) for the JUnit check, and the Python
# module with its pytest suite.
TEST_DEPS := doctest-dev ffmpeg chromium libxml2-utils python3-dev pybind11-dev python3-numpy \
             python3-pytest
FUZZ_DEPS := clang libclang-rt-14-dev
# Node for the browser test, from Debian, only where no node/npm is installed.
NODE_DEPS := nodejs npm
BROWSER_TESTS := tests/browser

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# ccache, where installed, makes rebuilding unchanged sources nearly free
# (CI's Release, Debug, sanitizer and fuzz builds share most translation units).
CCACHE := $(shell command -v ccache 2>/dev/null)
LAUNCHER := $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))

# The Python module is built for Debian's interpreter, whose packages
# (pybind11, numpy, pytest) TEST_DEPS installs.
PYTHON ?= /usr/bin/python3
TEST_CONFIG := -DMAPFKC_TESTS=ON -DMAPFKC_PYTHON=ON -DPython3_EXECUTABLE=$(PYTHON)

.PHONY: all deps demo-deps node-deps fuzz-deps build build-demo demo test test-debug test-asan \
        test-lean fuzz fuzz-build format clean

all: build

# Installs those of the packages $(1) that dpkg does not have; quick and
# silent when everything is present.
define install_missing
	@missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing >/dev/null; \
	fi
endef

demo-deps:
	$(call install_missing,$(DEMO_DEPS))

# Everything: the demo's packages and the tests' (make test).
deps: demo-deps
	$(call install_missing,$(TEST_DEPS))
	@command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || \
	  $(MAKE) --no-print-directory node-deps
	@$(MAKE) --no-print-directory $(BROWSER_TESTS)/node_modules/.package-lock.json

node-deps:
	$(call install_missing,$(NODE_DEPS))

# The browser test's npm packages, as locked: puppeteer-core drives the
# installed chromium and never downloads a browser. Reinstalled only when the
# lock file changes.
$(BROWSER_TESTS)/node_modules/.package-lock.json: $(BROWSER_TESTS)/package.json $(BROWSER_TESTS)/package-lock.json
	cd $(BROWSER_TESTS) && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error

fuzz-deps:
	$(call install_missing,$(FUZZ_DEPS))

# Everything, tests and the Python module included.
build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(TEST_CONFIG) $(LAUNCHER) >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)

# Only what the demo runs: the binary and its drawing module, no tests; and
# the Python module where its packages are installed (python3-dev,
# pybind11-dev), so that PYTHONPATH=$(BUILD)/python finds a whole package.
build-demo: demo-deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DMAPFKC_TESTS=OFF $(LAUNCHER) >/dev/null
	@cmake --build $(BUILD) -j$(JOBS) --target mapfkc
	@if grep -q '^MAPFKC_PYTHON:BOOL=ON' $(BUILD)/CMakeCache.txt; then \
	  cmake --build $(BUILD) -j$(JOBS) --target mapfkc_python; fi

demo: build-demo
	./$(BUILD)/mapfkc demo --out $(OUT)

test: build
	ctest --test-dir $(BUILD) -j$(JOBS) --output-on-failure

test-debug:
	$(MAKE) test BUILD=build-debug BUILD_TYPE=Debug

# Without the Python module: an instrumented module cannot be loaded into
# Debian's uninstrumented interpreter.
test-asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAPFKC_SANITIZE=ON \
	  -DMAPFKC_TESTS=ON -DMAPFKC_PYTHON=OFF $(LAUNCHER) >/dev/null
	@cmake --build build-asan -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  ctest --test-dir build-asan -j$(JOBS) --output-on-failure

# Without the drawing module, as on a machine without OpenCV and OSMesa
# (their CMake and pkg-config files are not even looked for).
test-lean: deps
	@cmake -S . -B build-lean -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DMAPFKC_RENDER=OFF \
	  -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON $(TEST_CONFIG) $(LAUNCHER) >/dev/null
	@cmake --build build-lean -j$(JOBS)
	ctest --test-dir build-lean -j$(JOBS) --output-on-failure

fuzz-build: demo-deps fuzz-deps
	@cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMAPFKC_FUZZ=ON -DMAPFKC_TESTS=OFF $(LAUNCHER) >/dev/null
	@cmake --build build-fuzz -j$(JOBS) --target fuzz_targets

# Each reader's fuzzer runs FUZZ_SECONDS, seeded from samples/ and tests/data/.
fuzz: fuzz-build
	./fuzz/run_all.sh build-fuzz $(FUZZ_SECONDS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-debug build-asan build-fuzz build-lean
