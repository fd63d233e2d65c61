# The two commands of the README: `make demo` and `make test`. Everything else is here for developers.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build demo test update-golden bench scenes screenshots test-asan fuzz clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || \
	  (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	@./$(BUILD)/seeground demo --out out/demo

test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# Rewrites tests/golden/*.png on purpose: look at them before committing.
update-golden: build
	@SG_UPDATE_GOLDEN=1 ./$(BUILD)/seeground_tests "[snapshot]"

# Rewrites screenshots/*.png from the inspector's scripted tour (needs xvfb-run).
screenshots: build
	@bash scripts/make-screenshots.sh

bench: build
	@bench/run_bench.sh $(BUILD)/seeground_bench

# libFuzzer over every parser of untrusted input, FUZZ_SECONDS each, in its own build folder.
FUZZ_SECONDS ?= 60
fuzz:
	@bash scripts/install-deps.sh --fuzz
	@FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) bash scripts/run-fuzz.sh

clean:
	rm -rf $(BUILD) $(BUILD).configure.log out

# Regenerates the shipped scenes from Debian's sweethome3d-furniture (BlendSwap CC-0 models only).
scenes: build
	@bash scripts/install-deps.sh --scenes
	@./$(BUILD)/seeground synth --all --out data/scenes
	@./$(BUILD)/seeground sheet data/scenes -o screenshots/scenes.png
