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

# Until the scenario runner lands, the main job is the most end-to-end thing
# there is: find the burger in the overhead camera, then one closed-loop trial
# at a Table I location (plan, track in MuJoCo, judge by Section V).
DEMO_DIR := out/demo
demo: build
	@mkdir -p $(DEMO_DIR)
	@echo "== spatula demo: overhead camera -> burger detection ($(DEMO_DIR)/detect.png)"
	@./$(BUILD_DIR)/spatula detect --park --burger 0.75,0.0 --overlay $(DEMO_DIR)/detect.png
	@echo "== spatula demo: pickup-and-flip trial at Table I location (0.75, 0.00, 0.073)"
	@./$(BUILD_DIR)/spatula trial --burger 0.75,0.0,0.073 --json $(DEMO_DIR)/trial.json \
	  --records $(DEMO_DIR)/trial.csv

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

clean:
	rm -rf build
