# Front end: `make` builds Release into build/, `make test` and `make validate` also install
# missing Debian packages first. See README.md.

BUILD_DIR := build
BUILD_TYPE := Release
JOBS := 2
DEBIAN_PACKAGES := g++ cmake make pkg-config libeigen3-dev libsundials-dev libhdf5-dev \
                   nlohmann-json3-dev libnlopt-dev libboost-dev libopenmpi-dev openmpi-bin gnuplot-nox libgtest-dev libbenchmark-dev libxdmf-dev libxml2-dev libmujoco-dev chromium ccache

.PHONY: all build build-tests configure deps test validate bench sanitize fuzz clean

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

# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (any report
# fails its test), in its own build folder.
SANITIZE_DIR := build-sanitize
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCVS_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j$(JOBS) --target cvs cvs_tests
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp \
	  ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j$(JOBS)

# libFuzzer (clang) on the case loader, the ISO-MME reader and the CSV reader, FUZZ_SECONDS each,
# from the committed seeds (tests/fuzz/corpus/) and a working corpus in $(FUZZ_DIR)/corpus/. Every
# crash, hang or sanitizer report lands in tests/fuzz/regressions/<target>/, which make test
# replays; the executions each target ran are printed at its end.
FUZZ_DIR := build-fuzz
FUZZ_SECONDS := 180
FUZZ_TARGETS := case_loader iso_mme_reader measured_csv_reader deck_import
fuzz:
	@$(MAKE) --no-print-directory deps DEBIAN_PACKAGES="$(DEBIAN_PACKAGES) clang"
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCVS_FUZZ=ON
	cmake --build $(FUZZ_DIR) -j$(JOBS) $(addprefix --target fuzz_,$(FUZZ_TARGETS))
	@status=0; for target in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$target tests/fuzz/regressions/$$target; \
	  before=$$(ls tests/fuzz/regressions/$$target | wc -l); \
	  echo "fuzzing $$target for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_DIR)/fuzz_$$target $(FUZZ_DIR)/corpus/$$target tests/fuzz/corpus/$$target \
	    -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
	    -artifact_prefix=tests/fuzz/regressions/$$target/ 2>&1 | \
	    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)" \
	    || true; \
	  if [ $$(ls tests/fuzz/regressions/$$target | wc -l) -gt $$before ]; then status=1; fi; \
	done; \
	if [ $$status -ne 0 ]; then echo "findings in tests/fuzz/regressions/: fix them, then commit them"; fi; \
	exit $$status

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
