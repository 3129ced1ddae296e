# The two commands of the README:
#   make demo   installs what is missing, builds, and runs the main job
#   make test   installs what is missing, builds, and runs every test
# Everything else here is a helper for them.

PRESET ?= release
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: demo test deps build library clean asan-test

deps:
	@bash scripts/install_deps.sh

build: deps
	@cmake --preset $(PRESET) >/dev/null
	@cmake --build --preset $(PRESET) -j $(JOBS)

# The plan library the planner warm-starts from (build/plan_library.cbor):
# pickup-and-flips over a grid of the grill. Rebuilt only when it is missing
# or was built for other options or another model.
library: build
	@./$(BUILD_DIR)/spatula library build

# The main job: the paper's Table I (scenarios/table1.yaml, 10 locations x 10
# perturbed trials, planned from the overhead camera), every trial in its own
# process; prints report.md. SCENARIO=... and OUT=... pick another.
SCENARIO ?= scenarios/table1.yaml
OUT ?= out/$(basename $(notdir $(SCENARIO)))
demo: library
	@rm -rf $(OUT)
	@./$(BUILD_DIR)/spatula run $(SCENARIO) --out $(OUT) --jobs $(JOBS)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

# The sanitizer build (address, undefined behaviour) and its tests, without
# the slow label; see README "Other builds".
asan-test: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS) -LE slow

clean:
	rm -rf build
