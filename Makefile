# ctvsim: the two README commands (`make demo`, `make test`) and the CI targets.
# Each target first installs the Debian packages it needs that are missing.

BUILD         ?= build/release
SANITIZE_BUILD ?= build/sanitize
FUZZ_BUILD    ?= build/fuzz
JOBS          ?= $(shell nproc)
WERROR        ?= OFF
# Sanitizer and fuzz builds: -O1 with line tables only (-g1) compiles in half the time of -O2 -g
# under ASan (measured: 168 s vs 78 s for physics/hydro/radiation_state_space.cpp) and still gives
# file:line stack traces.
CHECK_FLAGS   := -O1 -g1 -DNDEBUG
CTVSIM        := $(BUILD)/bin/ctvsim

BUILD_PACKAGES := cmake make g++ pkg-config libeigen3-dev libtbb-dev libode-dev nlohmann-json3-dev \
                  libsqlite3-dev doctest-dev librandom123-dev libcli11-dev libfmt-dev libcairo2-dev sqlite3
FUZZ_PACKAGES  := clang libclang-rt-14-dev
TEST_PACKAGES  := chromium

.PHONY: setup build demo test test-sanitize fuzz-smoke test-container clean

setup:
	@scripts/install-debian-packages.sh $(BUILD_PACKAGES)

build: setup
	@mkdir -p $(BUILD)
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCTVSIM_WERROR=$(WERROR) > $(BUILD)/configure.log 2>&1 \
	  || (cat $(BUILD)/configure.log && false)
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(CTVSIM)

test: build
	@scripts/install-debian-packages.sh $(TEST_PACKAGES)
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-sanitize: setup
	@scripts/install-debian-packages.sh $(TEST_PACKAGES)
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$(CHECK_FLAGS)" \
	  -DCTVSIM_SANITIZE=ON -DCTVSIM_BUILD_BENCH=OFF -DCTVSIM_WERROR=$(WERROR) > /dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target ctvsim_sanitize_suites
	@cd $(SANITIZE_BUILD) && CTVSIM_SANITIZED=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ctest --output-on-failure -j $(JOBS) -L sanitize

fuzz-smoke: setup
	@scripts/install-debian-packages.sh $(FUZZ_PACKAGES)
	@CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$(CHECK_FLAGS)" -DCTVSIM_FUZZ=ON \
	  -DCTVSIM_BUILD_TESTS=OFF -DCTVSIM_BUILD_BENCH=OFF > /dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzzers
	@scripts/fuzz-smoke.sh $(FUZZ_BUILD)/bin

# The cluster image: built with podman from a debootstrapped bookworm base, checked with a tiny campaign.
test-container:
	@scripts/container-test.sh

clean:
	rm -rf build

# The panel solver's long WAMIT comparisons, not part of `make test`: RM3 (two bodies, 5,832 panels,
# one period: about 80 s CPU, 2.7 GB) and the 12-period sweep of every WAMIT case (bench/bem/run.sh).
.PHONY: validate-bem
validate-bem: build
	@$(BUILD)/bin/test_bem_solver --test-case='RM3*'
	@VALIDATE=1 bench/bem/run.sh $(BUILD)
