# Dependencies, configuration and build of the executables (build/bin/).
BUILD ?= build
BIN := $(BUILD)/bin
JOBS ?= 2
CMAKE_BUILD_TYPE ?= Release

.PHONY: deps configure build test clean-build

# Installs missing Debian packages (a no-op when all are there; exits 2 when not root).
deps:
	@scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	@scripts/install-deps.sh
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

configure: $(BUILD)/CMakeCache.txt

# Always asks CMake; a no-op when nothing changed, so stages rerun only when a binary is relinked.
build: $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j$(JOBS) 2>&1 | grep -v -E '^\[ *[0-9]+%\] (Built target|Building|Linking)' || true
	@test -x $(BIN)/prep-features || { echo "build failed: see cmake --build $(BUILD)" >&2; exit 1; }

# The whole test suite through ctest (what .ci/run runs).
test: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 900

clean-build:
	rm -rf $(BUILD)
