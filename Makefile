# The README's two commands:
#   make        install what is missing, build, run the default scene
#   make test   build (if needed) and run the whole test suite
BUILD ?= build
JOBS  ?= 2

.PHONY: all setup build run test benchmark benchmark-fem benchmark-step42 benchmark-rolling benchmark-newton verify paper-example figures pin-answers clean

all: run

setup:
	@./tools/install_dependencies.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

run: build
	./$(BUILD)/dualcontact --output output/ball_halfspace prm/ball_halfspace.prm

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Rewrite the pinned answers (tests/answers/) from fresh runs: only on
# purpose, saying in the commit why they moved. CASES="scene/x cli/y" limits it.
pin-answers: build
	/usr/bin/python3 tests/answers.py pin --build $(BUILD) $(CASES)

benchmark: build
	/usr/bin/python3 tools/benchmark_halfspace.py $(BUILD)

benchmark-fem: build
	/usr/bin/python3 tools/benchmark_fem.py $(BUILD)

benchmark-step42: build
	/usr/bin/python3 tools/benchmark_step42.py $(BUILD)

benchmark-rolling: build
	/usr/bin/python3 tools/rolling_study.py $(BUILD)

benchmark-newton: build
	/usr/bin/python3 tools/benchmark_newton.py $(BUILD) --fem

verify: build
	/usr/bin/python3 tools/verify_fem.py $(BUILD)

paper-example: build
	/usr/bin/python3 tools/paper_example.py $(BUILD)

figures: build
	./tools/make_figures.sh $(BUILD)

clean:
	rm -rf $(BUILD) output
