# The two commands of README's Quick start, and a few more for developers.
#   make demo   install what is missing, build, run the main job on a built-in example
#   make test   install what is missing, build, run every test
# Both work as root on a fresh Debian 12 machine that has only git and make.

BUILD       ?= build
BUILD_ASAN  ?= build-asan
JOBS        ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian 12 packages the build and the tests need.
PACKAGES := g++ cmake pkg-config python3 yosys \
            libboost-graph-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev \
            libcli11-dev nlohmann-json3-dev libeigen3-dev libedit-dev clang-format gtkwave

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build demo test test-slow test-asan format format-check tidy bench bench-scale bench-iteration bench-iscas clean

deps:
	@missing=$$(for p in $(PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:" $$missing; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DMVLSIM_WERROR=ON $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@sh netlists/examples/demo.sh $(BUILD)/bin/mvlsim

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

test-slow: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L slow

# AddressSanitizer + UndefinedBehaviorSanitizer build of the same tests (run by CI).
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) -DMVLSIM_WERROR=ON -DMVLSIM_SANITIZE=ON -DMVLSIM_BENCH=OFF \
	  -DCMAKE_BUILD_TYPE=Debug $(CMAKE_FLAGS)
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --output-on-failure -j $(JOBS) -LE slow

FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

format:
	clang-format -i $(FORMAT_FILES)

format-check: deps
	clang-format --dry-run --Werror $(FORMAT_FILES)

TIDY_FILES = $(shell git ls-files 'engine/*.cpp' 'models/*.cpp' 'netlists/*.cpp' 'apps/*.cpp' 2>/dev/null)

tidy: build
	clang-tidy -p $(BUILD) --quiet $(TIDY_FILES)

# The benchmarks' own Release build (BUILD_RELEASE), $(1) = MVLSIM_BENCH (ON builds the bench
# executables too). GCC 12 gives -Wrestrict and -Wmaybe-uninitialized false positives at -O3 in
# libstdc++ string code, so those two stay warnings in this build. Their extra Debian packages
# are in BENCH_PACKAGES, installed by the bench targets only (not by `make test`).
BENCH_PACKAGES := iverilog verilator valgrind
BUILD_RELEASE  ?= build-release
define configure_release
cmake -S . -B $(BUILD_RELEASE) -DCMAKE_BUILD_TYPE=Release -DMVLSIM_BENCH=$(1) -DMVLSIM_WERROR=ON \
  "-DCMAKE_CXX_FLAGS=-Wno-error=restrict -Wno-error=maybe-uninitialized" $(CMAKE_FLAGS)
endef

bench-iteration: build
	$(BUILD)/bin/iteration_methods --benchmark_min_time=0.2

# The whole comparison in one run (bench/README.md, "compare_engines.py"): mvlsim --engine scalar
# and parallel, Icarus Verilog and Verilator on the peers' circuits, stimulus and checksum;
# writes bench/results.md (generated). Needs ../shared.   make bench BENCH_ARGS="--circuits c432"
BENCH_ARGS ?=
bench:
	@$(MAKE) --no-print-directory deps PACKAGES="$(PACKAGES) $(BENCH_PACKAGES)"
	$(call configure_release,OFF)
	cmake --build $(BUILD_RELEASE) --target mvlsim -j $(JOBS)
	python3 bench/compare_engines.py --mvlsim $(BUILD_RELEASE)/bin/mvlsim $(BENCH_ARGS)

# Generated netlists of 10^3 to 10^7 gates (bench/bench_scale.py): load time, bytes per gate,
# vectors/s; writes bench/results-scale.md. Slow (the 10^7 netlist is about 330 MB of text).
BENCH_SCALE_ARGS ?=
bench-scale:
	@$(MAKE) --no-print-directory deps PACKAGES="$(PACKAGES) $(BENCH_PACKAGES)"
	$(call configure_release,ON)
	cmake --build $(BUILD_RELEASE) --target scale_load -j $(JOBS)
	python3 bench/bench_scale.py --scale-load $(BUILD_RELEASE)/bin/scale_load $(BENCH_SCALE_ARGS)

# mvlsim run beside Icarus Verilog on the ISCAS circuits (bench/README.md); needs ../shared.
#   make bench-iscas BENCH_ISCAS_ARGS=--quick
BENCH_ISCAS_ARGS ?=

bench-iscas:
	@$(MAKE) --no-print-directory deps PACKAGES="$(PACKAGES) $(BENCH_PACKAGES)"
	$(call configure_release,OFF)
	cmake --build $(BUILD_RELEASE) --target mvlsim -j $(JOBS)
	python3 bench/iscas_throughput.py --mvlsim $(BUILD_RELEASE)/bin/mvlsim $(BENCH_ISCAS_ARGS)

clean:
	rm -rf $(BUILD) $(BUILD_ASAN)
