# The two commands of the README:
#   make demo   installs what is missing, builds, and runs the main job
#   make test   installs what is missing, builds, and runs every test
# Everything else here is a helper for them.

PRESET ?= release
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: demo test deps build clean

deps:
	@bash scripts/install_deps.sh

build: deps
	@cmake --preset $(PRESET) >/dev/null
	@cmake --build --preset $(PRESET) -j $(JOBS)

demo: build
	@./$(BUILD_DIR)/spatula demo

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

clean:
	rm -rf build
