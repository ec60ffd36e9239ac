# granpipe: the two commands a new user needs are `make run` and `make test`.
# Both first install any missing Debian package (apt-get), then build.

BUILD      ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS       ?= $(shell nproc)
STEPS      ?=
CMAKE_FLAGS ?=
EXTRA_PACKAGES ?=

# Debian 12 packages the build needs (see README.md, "Dependencies").
DEB_PACKAGES := g++ cmake make pkg-config libtomlplusplus-dev libcli11-dev libfmt-dev \
  nlohmann-json3-dev libcairo2-dev libplplot-dev plplot-driver-cairo libfftw3-dev \
  libgsl-dev libgtest-dev libgmock-dev libbenchmark-dev ffmpeg zlib1g-dev python3-vtk9 \
  help2man bash-completion python3-yaml pybind11-dev python3-dev python3-numpy python3-pandas \
  python3-pytest python3-matplotlib chromium \
  libopenmpi-dev openmpi-bin \
  libhdf5-dev python3-h5py

.PHONY: all deps build install run test asan validate bench bench-lammps fuzz reproduce format clean

all: build

deps:
	@missing=""; for p in $(DEB_PACKAGES) $(EXTRA_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "granpipe: installing missing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

# After deps even under `make -j`; a configuration that fails leaves no cache behind that
# would make the next `make` skip it.
$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) || { rm -f $@; exit 1; }

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The binary, libraries, headers, CMake package, man page and bash completion under
# PREFIX (README.md, "Install"); sudo for a system prefix is the caller's.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The paper's run (scenario poschel1992, 200,000 steps) into runs/poschel1992-<stamp>.
run: build
	./$(BUILD)/granpipe run poschel1992 $(if $(STEPS),--steps $(STEPS),)

# Whole suite: warnings as errors, the release build's tests, then every test again (unit,
# CLI and integration) under AddressSanitizer + UndefinedBehaviorSanitizer.
test: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGRANPIPE_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE validate
	$(MAKE) asan

# The tests but the long validation runs, in a sanitizer build; the CLI tests run that
# build's granpipe (GRANPIPE_BIN, tests/CMakeLists.txt), so the runs they start are checked
# too.
# -O1, as the sanitizers advise for test runs: the same checks, several times faster than -O0.
# The whole build: ctest's names are not all targets (the corpus shards share one program).
asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
	  -DGRANPIPE_WERROR=ON -DGRANPIPE_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -LE validate

# Long validation runs (minutes to hours); not part of CI.
validate: build
	cd $(BUILD) && ctest --output-on-failure -L validate

bench: build
	./$(BUILD)/granpipe bench

# granpipe against LAMMPS (Debian's lammps, GRANULAR package) on the same systems, one
# core each (docs/performance.md, "Against LAMMPS"); installs lammps if missing.
bench-lammps:
	$(MAKE) build EXTRA_PACKAGES=lammps
	BUILD=$(BUILD) bench/lammps/compare.sh

# The parsers under libFuzzer with ASan + UBSan (clang; docs/verification.md, "Fuzzing"):
# each harness of tests/fuzz runs FUZZ_SECONDS (default 60) from the corpus in
# tests/fuzz/corpus/; findings land in $(FUZZ_BUILD)/findings/. Installs clang if missing.
FUZZ_HARNESSES := scenario set_override csv_state lammps_data lammps_dump checkpoint
fuzz:
	$(MAKE) deps EXTRA_PACKAGES="clang libclang-rt-14-dev"
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
	  "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" -DGRANPIPE_FUZZ=ON $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_HARNESSES))
	FUZZ_BUILD=$(FUZZ_BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run_fuzz.sh

# The measurements of docs/reproduction.md (about 5 minutes on 2 cores) into repro/.
REPRO ?= repro
reproduce: build
	rm -rf $(REPRO) && mkdir -p $(REPRO)
	./$(BUILD)/granpipe run poschel1992 --out $(REPRO)/run -q
	./$(BUILD)/granpipe twin poschel1992 --epsilon 1e-9 --out $(REPRO)/twin -q
	./$(BUILD)/granpipe ensemble poschel1992 --seeds 8 --jobs 2 --out $(REPRO)/ens-mono
	./$(BUILD)/granpipe ensemble poschel1992-gauss --seeds 8 --jobs 2 --out $(REPRO)/ens-gauss
	./$(BUILD)/granpipe compare $(REPRO)/ens-mono $(REPRO)/ens-gauss > $(REPRO)/compare.json
	@echo "granpipe: measurements in $(REPRO)/ (see docs/reproduction.md)"

format:
	find src tests bench -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
