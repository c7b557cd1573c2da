# Thin driver around CMake/CTest. `make demo` and `make test` work on a fresh Debian machine.
BUILD_DIR ?= build/release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEMO_DIR ?= out/demo

# Exactly the Debian packages the build, tests, benchmarks and plots need (chromium: headless check
# that coral-report bundles render).
PACKAGES := cmake g++ make pkg-config libeigen3-dev libyaml-cpp-dev libfftw3-dev libsuitesparse-dev \
  libboost-program-options-dev libboost-iostreams-dev libboost-filesystem-dev libboost-system-dev \
  libgnuplot-iostream-dev gnuplot-nox libgtest-dev libgmock-dev libbenchmark-dev \
  chromium

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build test demo bench clean

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	else echo "all build packages present"; fi

configure:
	@[ -f $(BUILD_DIR)/CMakeCache.txt ] || cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: deps build
	ctest --test-dir $(BUILD_DIR) -j $(JOBS) --output-on-failure --timeout 600

demo: deps build
	$(BUILD_DIR)/bin/coral-rao templates/seed_spar.yaml -o $(DEMO_DIR)
	$(BUILD_DIR)/bin/coral-rao templates/seed_spar_wamit.yaml -o $(DEMO_DIR)/database
	$(BUILD_DIR)/bin/coral-report templates/studies/spar_screening.yaml -o $(DEMO_DIR)/screening
	$(BUILD_DIR)/bin/coral-report templates/studies/tensioner_demo.yaml -o $(DEMO_DIR)/tensioner -j $(JOBS)
	@echo "demo results and plots: $(DEMO_DIR)/ (summary.json, rao.csv, natural_periods.csv, response.csv, *.png, *.svg)"
	@echo "the same spar on the generated database data/spar: $(DEMO_DIR)/database/"
	@echo "demo report: $(DEMO_DIR)/screening/report.html (three seed-spar variants compared)"
	@echo "tensioner study (600-s storms, not design values): $(DEMO_DIR)/tensioner/report.html"

bench: deps build
	bash bench/run_all.sh $(BUILD_DIR)

clean:
	rm -rf build out
