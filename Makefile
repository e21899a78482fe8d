# The README's two commands:
#   make        install what is missing, build, run the default scene
#   make test   build (if needed) and run the whole test suite
BUILD ?= build
JOBS  ?= 2
# The studies import the Python package from the source tree.
STUDY = PYTHONPATH=$(CURDIR)/python /usr/bin/python3

.PHONY: all setup build run test docs benchmark-defaults benchmark benchmark-halfspace-scale benchmark-rough-contact benchmark-fem benchmark-step42 benchmark-rolling benchmark-newton verify paper-example figures pin-answers clean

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
	$(STUDY) tests/answers.py pin --build $(BUILD) $(CASES)

# The reference pages made from the program (doc/parameters.md, the schema
# block of doc/summary.md); a test fails while they are stale.
docs: build
	/usr/bin/python3 tools/make_reference_docs.py $(BUILD)/dualcontact

benchmark-defaults: build
	$(STUDY) benchmarks/defaults/run.py $(BUILD)

benchmark: build
	$(STUDY) benchmarks/halfspace/run.py $(BUILD)

benchmark-halfspace-scale: build
	$(STUDY) benchmarks/halfspace_scale/run.py $(BUILD)

benchmark-rough-contact: build
	$(STUDY) benchmarks/rough_contact/run.py $(BUILD)

benchmark-fem: build
	$(STUDY) benchmarks/fem/run.py $(BUILD)

benchmark-step42: build
	$(STUDY) benchmarks/step42/run.py $(BUILD)

benchmark-rolling: build
	$(STUDY) benchmarks/rolling/run.py $(BUILD)

benchmark-newton: build
	$(STUDY) benchmarks/newton/run.py $(BUILD) --fem

verify: build
	$(STUDY) benchmarks/verification/run.py $(BUILD)

paper-example: build
	$(STUDY) benchmarks/paper_example/run.py $(BUILD)

figures: build
	./benchmarks/paper_example/make_figures.sh $(BUILD)

clean:
	rm -rf $(BUILD) output
