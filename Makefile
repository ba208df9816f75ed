# The README's two commands, `make demo` and `make test`, start here. Each installs what is
# missing (Debian packages only), builds in Release with assertions on, then does its job.

BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CONTEXTSLAM := $(BUILD_DIR)/bin/contextslam
DEMO_LOG := data/samples/store-like.clf.gz

.PHONY: all deps build demo test clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	$(CONTEXTSLAM) map $(DEMO_LOG) -o out/demo --method fused
	@echo "demo: open out/demo/map.png (map.pgm + map.yaml, context.json, trajectory.tum, graph.g2o, cross_check.png, filter/, report.json beside it)"

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD_DIR) out
