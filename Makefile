# SPDX-License-Identifier: MIT
# The front door. `make demo` and `make test` set everything up on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES := cmake g++ make pkg-config libz3-dev z3 cvc5 libgmp-dev libeigen3-dev libcli11-dev \
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libgtest-dev libgmock-dev \
  libyaml-cpp-dev libbenchmark-dev zlib1g-dev clang-format python3
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all setup build test unit golden golden-update demo bench format clean

all: build

# Installs only what is missing; runs `apt-get update` only then.
setup:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | \
	  grep -q 'ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make setup: installing$$(echo ' '$$missing)"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/Makefile: CMakeLists.txt
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null

build: $(BUILD)/Makefile
	cmake --build $(BUILD) -j $(JOBS)

test: setup
	$(MAKE) --no-print-directory build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

golden-update: build
	bash tests/golden/update.sh $(BUILD)/bin

demo: setup
	$(MAKE) --no-print-directory build
	PATH=$(CURDIR)/$(BUILD)/bin:$$PATH bash examples/autonomy.sh maps/environment-1.yaml \
	  --start 1,1,0 --goal 8.5,1.5 --seed 1 --out out/demo

bench: setup
	$(MAKE) --no-print-directory build
	PATH=$(CURDIR)/$(BUILD)/bin:$$PATH bash bench/run.sh out/bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD) out

# Fuzzing (docs/fuzzing.md): every file reader under libFuzzer, ASan and UBSan (clang), each for
# FUZZ_SECONDS, one after another; a table of executions and findings; exit 1 on any finding.
FUZZ_SECONDS ?= 60
FUZZ_BUILD ?= build-fuzz
.PHONY: fuzz
fuzz:
	@$(MAKE) --no-print-directory setup PACKAGES="$(PACKAGES) clang libclang-rt-14-dev"
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DAUTONAV_FUZZ=ON >/dev/null
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzzers
	bash fuzz/run.sh $(FUZZ_BUILD)/fuzz $(FUZZ_SECONDS) out/fuzz
