# Front end: `make` builds Release into build/, `make test` and `make validate` also install
# missing Debian packages first. See README.md.

BUILD_DIR := build
BUILD_TYPE := Release
JOBS := 2
DEBIAN_PACKAGES := g++ cmake make pkg-config libeigen3-dev libsundials-dev libhdf5-dev \
                   nlohmann-json3-dev libnlopt-dev gnuplot-nox libgtest-dev libbenchmark-dev chromium ccache

.PHONY: all build build-tests configure deps test validate bench clean

all: build

# Configure once; afterwards CMake re-runs itself when CMakeLists.txt or a glob changes.
configure:
	@if [ ! -f $(BUILD_DIR)/CMakeCache.txt ]; then \
	  cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE); \
	fi

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# What the tests need: the cvs program (the tests run it) and the test program, not the benchmarks.
build-tests: configure
	cmake --build $(BUILD_DIR) -j$(JOBS) --target cvs cvs_tests

# Install only the missing packages; apt-get update only when something is missing.
deps:
	@missing=""; \
	for package in $(DEBIAN_PACKAGES); do \
	  status=$$(dpkg-query -W -f='$${Status}' "$$package" 2>/dev/null || true); \
	  case "$$status" in *"install ok installed"*) ;; *) missing="$$missing $$package" ;; esac; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then as_root=""; else as_root="sudo"; fi; \
	  $$as_root apt-get update; \
	  $$as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	fi

# Steps run in sequence inside the recipe, so `make -j` cannot build before deps finish.
test: deps
	@$(MAKE) --no-print-directory build-tests
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

# The hidden-effect exercises are diagnosed first, so that the report links their pages: $(JOBS)
# at a time (each on $(JOBS) threads, so that no core idles while one of them runs serially), each
# into its own log, printed in order once all are done. A failing diagnosis does not stop the
# others or the validation, but makes the target fail.
validate: deps
	@$(MAKE) --no-print-directory configure
	cmake --build $(BUILD_DIR) -j$(JOBS) --target cvs
	@status=0; logs="$(BUILD_DIR)/diagnose-logs"; rm -rf "$$logs"; mkdir -p "$$logs"; \
	printf '%s\n' cases/hidden_effects/*.json | \
	  xargs -P $(JOBS) -n 1 sh -c '"$$0" diagnose "$$3" --depth 2 -j "$$1" > "$$2/$$(basename "$$3" .json).log" 2>&1' \
	    "$(BUILD_DIR)/cvs" $(JOBS) "$$logs" || status=1; \
	cat "$$logs"/*.log; \
	$(BUILD_DIR)/cvs validate --cases cases --out out || status=1; \
	exit $$status

bench: build
	$(BUILD_DIR)/cvs_bench

clean:
	rm -rf $(BUILD_DIR)
