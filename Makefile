# texkit: the two commands that do all the set-up on a fresh Debian 12 machine.
#   make demo   install what is missing, build, bake and render the samples,
#               and make docs/gallery/ from them
#   make test   install what is missing, build, run the whole test suite
# Other targets: build, install (PREFIX=/usr/local, DESTDIR), bench, clean, deps.

BUILD   ?= build
PREFIX  ?= /usr/local
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
  CMAKE_FLAGS += -DTEXKIT_WERROR=ON
endif

# Debian packages: libraries to build against, and the peer tools that the
# tests and benchmarks compare with.
DEB_PACKAGES = build-essential cmake pkg-config \
  libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools \
  libopenexr-dev openexr libimath-dev libcli11-dev libgtest-dev \
  nlohmann-json3-dev libtinyobjloader-dev \
  libtiff-dev libdeflate-dev zlib1g-dev libspng-dev libtiff-tools pngcheck \
  libnvtt-bin libosmesa6-dev time

.PHONY: all deps build test demo bench install clean

all: build

deps:
	@bash scripts/install-deps.sh $(DEB_PACKAGES)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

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
	rm -rf $(BUILD)
	$(MAKE) -C samples clean
