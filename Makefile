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
# chromium, xmllint (libxml2-utils) for the JUnit check, the Python module
# with its pytest suite, and ccache, which lets the test runs' several builds
# (and every later run) share what they compile.
TEST_DEPS := doctest-dev ffmpeg chromium libxml2-utils python3-dev pybind11-dev python3-numpy \
             python3-pytest ccache
FUZZ_DEPS := clang libclang-rt-14-dev
LINT_DEPS := clang-format clang-tidy
# `pip install .` offline: Debian's pip, setuptools and wheel, in a venv.
PIP_DEPS := python3-pip python3-setuptools python3-wheel python3-venv
# Node for the browser test, from Debian, only where no node/npm is installed.
NODE_DEPS := nodejs npm
BROWSER_TESTS := tests/browser

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# ccache, where installed, makes rebuilding unchanged sources nearly free
# (CI's Release, Debug, sanitizer and fuzz builds share most translation units).
# Looked up when a build starts, not when make starts, so that the build
# right after `make deps` installed it already uses it.
CCACHE = $(shell command -v ccache 2>/dev/null)
LAUNCHER = $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))
# Paths relative to the checkout, and the build folder left out of the hash,
# so that a fresh clone elsewhere (as CI makes one per run) reuses what an
# earlier clone compiled; sources whose flags name the checkout (the test
# data's path) still compile anew.
export CCACHE_BASEDIR ?= $(CURDIR)
export CCACHE_NOHASHDIR ?= true

# The Python module is built for Debian's interpreter, whose packages
# (pybind11, numpy, pytest) TEST_DEPS installs.
PYTHON ?= /usr/bin/python3
TEST_CONFIG := -DMAPFKC_TESTS=ON -DMAPFKC_PYTHON=ON -DPython3_EXECUTABLE=$(PYTHON) \
               -DCMAKE_EXPORT_COMPILE_COMMANDS=ON

.PHONY: all deps demo-deps node-deps fuzz-deps lint-deps pip-deps pip-check build build-demo demo test test-debug \
        test-asan test-tsan test-lean fuzz fuzz-build format lint clean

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

lint-deps:
	$(call install_missing,$(LINT_DEPS))

pip-deps:
	$(call install_missing,$(PIP_DEPS))

# `pip install .` as a Python user runs it, offline (pyproject.toml), into a
# fresh venv that sees Debian's numpy; then the installed module judges a plan
# as `mapfkc validate` does.
PIP_VENV := build-pip/venv
pip-check: deps pip-deps
	rm -rf $(PIP_VENV)
	$(PYTHON) -m venv --system-site-packages $(PIP_VENV)
	CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) $(PIP_VENV)/bin/pip install --no-build-isolation --no-index -q .
	cd /tmp && $(CURDIR)/$(PIP_VENV)/bin/python -c "import mapfkc, sys; \
	  r = mapfkc.validate(mapfkc.read_plan(sys.argv[1])); \
	  assert r.valid, r; assert mapfkc.__file__.startswith('$(CURDIR)/$(PIP_VENV)/'), mapfkc.__file__; \
	  print('pip install: mapfkc', mapfkc.__version__, 'from', mapfkc.__file__)" \
	  $(CURDIR)/tests/data/validator/spec_example.json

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

# The threaded code under ThreadSanitizer: the parallel bench runs (bench -j)
# and the tests that run them. The Python module's threads need an
# instrumented interpreter, so its thread test stays in the Release suite.
TSAN_TESTS := test_bench test_cli
TSAN_REGEX := parallel runs call every task|bench -j 2 gives the rows of -j 1
test-tsan: deps
	@cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAPFKC_SANITIZE_THREAD=ON \
	  -DMAPFKC_TESTS=ON -DMAPFKC_PYTHON=OFF -DMAPFKC_RENDER=OFF -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON \
	  $(LAUNCHER) >/dev/null
	@cmake --build build-tsan -j$(JOBS) --target mapfkc $(TSAN_TESTS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir build-tsan -j$(JOBS) --output-on-failure -R '$(TSAN_REGEX)'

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

# Every C++ file as clang-format writes it, and clang-tidy's checks
# (.clang-tidy) over every source of the parts and the CLI, read from the
# Release build's compile commands.
LINT_SOURCES = $$(git ls-files '*/src/*.cpp' | grep -v '^tests/')
lint: lint-deps build
	@clang-format --dry-run -Werror $$(git ls-files '*.cpp' '*.hpp')
	@echo "clang-format: $$(git ls-files '*.cpp' '*.hpp' | wc -l) files as formatted"
	@run-clang-tidy -quiet -p $(BUILD) -j $(JOBS) -extra-arg=-Wno-unknown-warning-option \
	  $(LINT_SOURCES) > $(BUILD)/clang-tidy.log 2>&1 || { grep -E 'warning:|error:' $(BUILD)/clang-tidy.log; exit 1; }
	@echo "clang-tidy: $$(echo $(LINT_SOURCES) | wc -w) sources clean"

clean:
	rm -rf build build-debug build-asan build-tsan build-fuzz build-lean
