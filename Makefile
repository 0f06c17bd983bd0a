# RapidAnatomy, for people: `make demo` and `make test` on a fresh Debian 12 machine.
# Both install the Debian packages that are missing (and say which), configure, build and run.

BUILD     ?= build
BUILDTYPE ?= Release
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
PREFIX    ?= /usr/local
DEMO_DIR  ?= demo-output

# Everything the build, the tests and the demo need, by Debian package name.
PACKAGES := cmake make g++ pkg-config ccache \
  libvtk9-dev python3-vtk9 libinsighttoolkit5-dev libgdcm-dev libgdcm-tools zlib1g-dev \
  libcgal-dev libgeos-dev libgmp-dev libmpfr-dev libcli11-dev nlohmann-json3-dev libgtest-dev tetgen \
  libmeshoptimizer-dev libeigen3-dev libopencv-dev xvfb xauth \
  libtinygltf-dev gltfpack python3-dev

# Only the tests need these: a headless browser opens the HTML report and the scene pages (driven
# by npm's puppeteer-core); ParaView builds and runs the plugin; Snakemake runs the cohort
# workflow. Node.js (from deps) also runs the Khronos glTF validator and ESLint.
TEST_PACKAGES := chromium paraview paraview-dev snakemake universal-ctags python3-numpy

# pvpython comes in python3-paraview, which conflicts with python3-vtk9 (both ship `vtkmodules`)
# and so with libvtk9-dev: it is unpacked into the build tree instead of installed.
PARAVIEW_PYTHON := $(BUILD)/paraview-python

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
CCACHE := $(shell command -v ccache 2>/dev/null)

SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# Debian's ITK 5.2 headers know GCC alone (itk_compiler_detection.h stops on clang); the fuzz build
# reads a copy of them whose detection takes clang (told to present itself as GCC 10, whose
# dialect it speaks) for GCC.
ITK_HEADERS := /usr/include/ITK-5.2
FUZZ_ITK := $(abspath $(FUZZ_BUILD))/itk-include
DATA_DIR ?= $(abspath ../shared/data)
SANITIZERS := -fsanitize=address,undefined -fno-omit-frame-pointer
# The tests `make sanitize` runs: CI gives it the unit tests alone (make sanitize SANITIZE_LABELS=unit).
SANITIZE_LABELS ?= unit|data

.PHONY: all deps test-deps install-packages configure build test demo install format clean sanitize fuzz

all: build

# Node.js bundles the scene page's viewer at build time (npm's three and esbuild, from
# package-lock.json): Debian's nodejs and npm unless a Node.js with npm is already there.
deps:
	@$(MAKE) --no-print-directory install-packages LIST="$(PACKAGES)"
	@command -v npm >/dev/null 2>&1 || $(MAKE) --no-print-directory install-packages LIST="nodejs npm"
	@if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then \
	  echo "npm ci (package-lock.json)"; npm ci --no-audit --no-fund; fi

test-deps:
	@$(MAKE) --no-print-directory install-packages LIST="$(TEST_PACKAGES)"
	@if [ ! -x $(PARAVIEW_PYTHON)/usr/bin/pvpython ]; then \
	  echo "Unpacking python3-paraview (pvpython) into $(PARAVIEW_PYTHON)"; \
	  rm -rf $(PARAVIEW_PYTHON).part && mkdir -p $(PARAVIEW_PYTHON).part && \
	  version=$$(dpkg-query -W -f='$${Version}' paraview) && \
	  (cd $(PARAVIEW_PYTHON).part && { apt-get download -qq "python3-paraview=$$version" || \
	    { $(SUDO) apt-get update -qq && apt-get download -qq "python3-paraview=$$version"; }; }) && \
	  dpkg-deb -x $(PARAVIEW_PYTHON).part/python3-paraview_*.deb $(PARAVIEW_PYTHON).part/root && \
	  rm -rf $(PARAVIEW_PYTHON) && mv $(PARAVIEW_PYTHON).part/root $(PARAVIEW_PYTHON) && \
	  rm -rf $(PARAVIEW_PYTHON).part; \
	fi

install-packages:
	@missing=""; for p in $(LIST); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILDTYPE) -DCMAKE_INSTALL_PREFIX=$(PREFIX) \
	  $(if $(CCACHE),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The tests build the ParaView plugin too (a second build of the filter modules, against
# ParaView's VTK).
test: test-deps configure
	cmake $(BUILD) -DRAPIDANATOMY_PARAVIEW_PLUGIN=ON -DRAPIDANATOMY_PARAVIEW_PYTHON_ROOT=$(abspath $(PARAVIEW_PYTHON))
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The report's pictures need an X display: Xvfb (installed by deps) stands in on a headless machine.
REPORT := $(BUILD)/bin/rapid-anatomy report $(DEMO_DIR)/liver $(DEMO_DIR)/gallbladder --output $(DEMO_DIR)/report.html
# The phantom's whole patient: every organ, touching but never interpenetrating.
SCENE := $(BUILD)/bin/rapid-anatomy scene --labels $(DEMO_DIR)/phantom/labels.nii.gz --output $(DEMO_DIR)/scene
XRUN = if [ -z "$$DISPLAY" ] && command -v xvfb-run >/dev/null 2>&1; then \
	  echo xvfb-run $(1); xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" $(1); \
	else echo $(1); $(1); fi

demo: build
	$(BUILD)/bin/rapid-anatomy demo --output $(DEMO_DIR)
	@$(call XRUN,$(REPORT))
	@$(call XRUN,$(SCENE) > $(DEMO_DIR)/scene.json)
	@echo "Scene: $(DEMO_DIR)/scene (index.html opens it in a browser or a headset; scene.glb, report.html; figures in $(DEMO_DIR)/scene/report.json)"

# The unit tests (and the data tests, which fit the time) under AddressSanitizer and
# UndefinedBehaviorSanitizer, in a build tree of their own. VTK's own singletons live until exit,
# so leak checking is off; any other report stops the test (halt_on_error), but for the
# third-party code Testing/ubsan.supp names.
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAPIDANATOMY_WRAP_PYTHON=OFF \
	  -DCMAKE_CXX_FLAGS="$(SANITIZERS)" -DCMAKE_C_FLAGS="$(SANITIZERS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZERS)" -DCMAKE_SHARED_LINKER_FLAGS="$(SANITIZERS)" \
	  $(if $(CCACHE),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$(abspath Testing/ubsan.supp) \
	  ctest -L "$(SANITIZE_LABELS)" -j $(JOBS) --output-on-failure

# libFuzzer on the readers, label map -> contours and contours -> surface, FUZZ_SECONDS each
# (make fuzz FUZZ_SECONDS=600), with clang and AddressSanitizer; finds go to $(FUZZ_BUILD)/fuzz-finds.
fuzz: deps
	@$(MAKE) --no-print-directory install-packages LIST="clang libfuzzer-14-dev"
	@if [ ! -f $(FUZZ_ITK)/itk_compiler_detection.h ]; then mkdir -p $(FUZZ_BUILD) && \
	  cp -r $(ITK_HEADERS) $(FUZZ_ITK).part && \
	  sed -i 's/^#  if ITK_COMPILER_IS_GNU$$/#  if ITK_COMPILER_IS_GNU || ITK_COMPILER_IS_Clang/' \
	    $(FUZZ_ITK).part/itk_compiler_detection.h && mv $(FUZZ_ITK).part $(FUZZ_ITK); fi
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF -DRAPIDANATOMY_WRAP_PYTHON=OFF \
	  -DRAPIDANATOMY_FUZZ=ON -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address -fgnuc-version=10.0 -I$(FUZZ_ITK)" \
	  -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address" \
	  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address" \
	  $(if $(CCACHE),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz-targets
	Testing/Fuzz/run-fuzzers.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(DATA_DIR)

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

format:
	find Filters Modules Rendering Testing -name '*.h' -o -name '*.cxx' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) $(DEMO_DIR)
