# carena: every target installs missing Debian packages, configures, builds and runs.
BUILD      ?= build
ASAN_BUILD ?= build-asan
BENCH_BUILD ?= build-bench
TIDY_BUILD ?= build-tidy
JOBS       ?= $(shell nproc)
CASE       ?= cases/default.toml
CMAKE_ARGS ?=

.PHONY: all deps build run test validate bench asan tidy docs clean

all: build

deps:
	@scripts/install-deps

# Configuring every time is cheap and picks up new parts and test folders.
build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) > /dev/null
	cmake --build $(BUILD) -j$(JOBS)

## make run: the default case (the most representative short maneuvering case carena runs)
run: build
	$(BUILD)/carena run $(CASE)

## make test: every test (unit, regression and the short form of validation)
test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

## make validate: the full validation suite; writes docs/validation.md and its plots
validate: build
	mkdir -p $(BUILD)/validation
	cd $(BUILD) && CARENA_VALIDATE_FULL=1 CARENA_VALIDATION_DIR=$(CURDIR)/$(BUILD)/validation \
	  ctest --output-on-failure -L validation --output-junit validation/junit.xml; \
	  status=$$?; cd $(CURDIR) && scripts/validation-report $(BUILD)/validation docs && exit $$status

## make bench: benchmarks side by side (installs OpenFOAM v1912 for the peer runs)
bench:
	@scripts/install-deps --bench
	cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DCARENA_BUILD_BENCH=ON $(CMAKE_ARGS)
	cmake --build $(BENCH_BUILD) -j$(JOBS)
	bench/run-all $(BENCH_BUILD)

## make asan: Debug build with AddressSanitizer and UBSan, running the unit tests
asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCARENA_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(ASAN_BUILD) -j$(JOBS) --target unit-tests
	cd $(ASAN_BUILD) && ctest --output-on-failure -j$(JOBS) -L unit

## make tidy [FILES="src/a.cpp ..."]: clang-tidy (.clang-tidy) on the given sources, by default
## the .cpp files changed since the last commit. Its compile commands come from a configuration
## without precompiled headers (clang cannot read GCC's); configuring is enough, nothing is built.
tidy:
	@scripts/install-deps --lint
	cmake -S . -B $(TIDY_BUILD) -DCMAKE_BUILD_TYPE=Release -DCARENA_PRECOMPILED_HEADERS=OFF \
	  -DCARENA_BUILD_BENCH=ON $(CMAKE_ARGS) > /dev/null
	@files="$(or $(FILES),$(shell git diff --name-only --diff-filter=d HEAD -- '*.cpp'; \
	  git ls-files --others --exclude-standard -- '*.cpp'))"; \
	if [ -z "$$files" ]; then echo "tidy: no changed .cpp files (name some with FILES=...)"; \
	else clang-tidy -p $(TIDY_BUILD) --quiet --extra-arg=-Wno-unknown-warning-option $$files; fi

## make docs: regenerate docs/case-reference.md from the schemas
docs: build
	$(BUILD)/carena docs case-reference -o docs/case-reference.md

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(BENCH_BUILD) $(TIDY_BUILD)
