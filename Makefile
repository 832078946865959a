# texkit: the two commands that do all the set-up on a fresh Debian 12 machine.
#   make demo   install what is missing, build, bake and render the samples,
#               and make docs/gallery/ from them
#   make test   install what is missing, build, run the whole test suite
# Other targets: build, install (PREFIX=/usr/local, DESTDIR), bench, clean, deps,
#   test-sanitize  build in build-asan with -fsanitize=address,undefined and
#               run the unit, contract and corpus tests under it (CI)
#   fuzz        build the libFuzzer targets in build-fuzz (clang) and run
#               one: make fuzz FUZZ=scene FUZZ_SECONDS=3600 (fuzz/README.md)

BUILD   ?= build
PREFIX  ?= /usr/local
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
SANITIZE_LABELS ?= unit|contract|corpus
FUZZ ?= scene
FUZZ_SECONDS ?= 300
# ccache for the extra builds when it is there (the sanitizer build is a
# second full build in CI).
CCACHE := $(shell command -v ccache 2>/dev/null)
LAUNCHER := $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))
ifeq ($(CI),true)
  CMAKE_FLAGS += -DTEXKIT_WERROR=ON
endif

# Debian packages: libraries to build against, and the peer tools that the
# tests and benchmarks compare with; clang for libFuzzer (make fuzz) and the
# sanitizer build; Slurm and munge for the one-node cluster of the cluster tests.
DEB_PACKAGES = build-essential cmake pkg-config \
  libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools \
  libopenexr-dev openexr libimath-dev libcli11-dev libgtest-dev \
  nlohmann-json3-dev libtinyobjloader-dev \
  libtiff-dev libdeflate-dev zlib1g-dev libspng-dev libjpeg62-turbo-dev libisal-dev libtiff-tools pngcheck \
  libzstd-dev libastcenc-dev astcenc libnvtt-bin assimp-testmodels libosmesa6-dev time clang slurm-wlm munge

.PHONY: all deps build test test-sanitize fuzz demo bench install clean

all: build

deps:
	@bash scripts/install-deps.sh $(DEB_PACKAGES)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The sanitizer build, with clang (a third of GCC's time with the sanitizers:
# 14 s against 43 s for scene.cpp) and line tables only (-g1: enough for a
# report's stack): a report stops the program (cmake/TexkitHelpers.cmake),
# so any report fails its test. Leaks are detected; what OpenImageIO,
# OpenColorIO, OpenEXR and libtiff keep for the process's life is suppressed
# by library in cmake/sanitizer_defaults.cpp, built into every executable.
$(ASAN_BUILD)/CMakeCache.txt:
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  '-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG' \
	  -DTEXKIT_SANITIZE=address,undefined -DTEXKIT_BUILD_BENCH=OFF $(LAUNCHER) $(CMAKE_FLAGS)

test-sanitize: deps $(ASAN_BUILD)/CMakeCache.txt
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L '$(SANITIZE_LABELS)'

$(FUZZ_BUILD)/CMakeCache.txt:
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DTEXKIT_FUZZ=ON -DTEXKIT_BUILD_TESTS=OFF $(LAUNCHER) $(CMAKE_FLAGS)

# One fuzzer, on one core, for FUZZ_SECONDS; what it adds to the corpus goes
# to $(FUZZ_BUILD)/corpus/$(FUZZ), a crash to $(FUZZ_BUILD)/crash-*.
fuzz: deps $(FUZZ_BUILD)/CMakeCache.txt
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target texkit_fuzz_$(FUZZ)
	mkdir -p $(FUZZ_BUILD)/corpus/$(FUZZ)
	cd $(FUZZ_BUILD) && ./fuzz/texkit_fuzz_$(FUZZ) -max_total_time=$(FUZZ_SECONDS) \
	  -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
	  $(addprefix -dict=,$(abspath $(wildcard fuzz/$(FUZZ).dict))) \
	  corpus/$(FUZZ) $(abspath fuzz/corpus/$(FUZZ))

demo: build
	$(MAKE) -C samples -j $(JOBS) TEXKIT_BIN=$(abspath $(BUILD))/tools all gallery
	@echo
	@echo "demo: the assets and renders are in samples/out/; docs/gallery.md shows what each tool made"

bench: build
	bash bench/mipgen_vs_maketx.sh
	bash bench/bumpnormal_vs_peers.sh
	bash bench/spheremap_vs_exrenvmap.sh
	bash bench/texrender_vs_llvmpipe.sh
	bash bench/shadowbake_vs_llvmpipe.sh
	bash bench/plain_peers.sh
	bash bench/spheremap_prefilter.sh
	bash bench/gpu_vs_peers.sh
	bash bench/udim_vs_peers.sh
	bash bench/filtering_study.sh

# The tools into $(PREFIX)/bin, their man pages (section 1 and texrender.5)
# into $(PREFIX)/share/man, their bash completion into
# $(PREFIX)/share/bash-completion/completions, the library and headers;
# DESTDIR stages it all under another root (for packages).
install: build
	DESTDIR="$(DESTDIR)" cmake --install $(BUILD) --prefix $(PREFIX)
	@if [ -z "$(DESTDIR)" ]; then case ":$$PATH:" in \
	  *":$(PREFIX)/bin:"*) echo "install: the tools are in $(PREFIX)/bin, on your PATH" ;; \
	  *) echo "install: the tools are in $(PREFIX)/bin, which is not on your PATH:" \
	       "add it with  export PATH=\"$(PREFIX)/bin:\$$PATH\"" ;; esac; fi

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
	$(MAKE) -C samples clean
