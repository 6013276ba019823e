# eigenwork: `make run` serves the browser workbench, `make test` runs every test. Both install
# what is missing first (scripts/install-deps.sh, as root through apt-get): `make run` only what
# the page needs, `make test` everything.
SHELL := /bin/bash
NATIVE := build/native
WASM := build/wasm
JOBS ?= $(shell nproc)
PORT ?= 8080
export NODE_PATH := /usr/share/nodejs

# Caches outside the clone, shared by every clone of this machine (and so by CI's fresh clones):
# source packages, the WASM dependency builds and ccache's compiler cache (native and, through
# emcc's compiler wrapper, WebAssembly). Paths are hashed relative to the clone (CCACHE_BASEDIR).
EW_CACHE := $(shell bash scripts/cache-dir.sh)
export EIGENWORK_CACHE := $(EW_CACHE)
export CCACHE_DIR ?= $(EW_CACHE)/ccache
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_MAXSIZE ?= 10G
export EM_COMPILER_WRAPPER := ccache
# Ninja's progress line: finished/total, percentage, elapsed seconds.
export NINJA_STATUS := [%f/%t %p %es] 
CMAKE_COMMON := -G Ninja -DCMAKE_BUILD_TYPE=Release -DEIGENWORK_CACHE=$(EW_CACHE)
STEP := bash scripts/step.sh
# How long each step takes on this 2-core machine, cold (empty caches) / warm (a fresh clone after
# another one was built); measured, README "Set up and run".
T_DEPS_WEB := 30 s with nothing installed, seconds otherwise
T_DEPS := 70 s with nothing installed, seconds otherwise
T_CONFIGURE := a few seconds
T_NATIVE := 11 min cold, 30 s warm
T_WASM_DEPS := 2.5 min cold, 0 s once built
T_WASM := 6 min cold, 4 min warm (links are not cached)
T_WEB_APP := 5.5 min cold, 1.3 min warm
T_TESTS := 6.5 min

.PHONY: docs all deps deps-web build native web web-app test test-native test-wasm test-e2e run desktop \
        validate bench clean

all: build

deps:
	@$(STEP) 1/7 "packages: compilers, libraries, GUI, test and reference tools" "$(T_DEPS)" bash scripts/install-deps.sh all

deps-web:
	@$(STEP) 1/3 "packages the browser workbench needs" "$(T_DEPS_WEB)" bash scripts/install-deps.sh web

# The whole native tree: engine, UI, headless runner, tests and benchmarks.
native: deps
	@$(STEP) 2/7 "configure the native build" "$(T_CONFIGURE)" \
	  cmake -S . -B $(NATIVE) $(CMAKE_COMMON) -DCMAKE_C_COMPILER_LAUNCHER=ccache \
	    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DEIGENWORK_BUILD_TESTS=ON -DEIGENWORK_BUILD_BENCH=ON
	@$(STEP) 3/7 "build native: engine, UI, headless runner, tests, benchmarks" "$(T_NATIVE)" cmake --build $(NATIVE) -j$(JOBS)

# The whole WebAssembly tree: the page, the engine tests under node, the cross-build benchmarks.
web: deps
	@$(STEP) 4/7 "build the WASM dependencies: NLopt, CSDP, Eigen's BLAS/LAPACK" "$(T_WASM_DEPS)" bash scripts/build-wasm-deps.sh
	@$(STEP) 5/7 "configure the WASM build" "$(T_CONFIGURE)" \
	  emcmake cmake -S . -B $(WASM) $(CMAKE_COMMON) -DEIGENWORK_BUILD_TESTS=ON -DEIGENWORK_BUILD_BENCH=ON
	@$(STEP) 6/7 "build WASM: page, engine tests, benchmarks" "$(T_WASM)" cmake --build $(WASM) -j$(JOBS)

# The page alone (build/web): what `make run` needs.
web-app: deps-web
	@$(STEP) 2/3 "build the WASM dependencies: NLopt, CSDP, Eigen's BLAS/LAPACK" "$(T_WASM_DEPS)" bash scripts/build-wasm-deps.sh
	@$(STEP) 3/3 "build the browser workbench (build/web)" "$(T_WEB_APP)" bash -c '\
	  emcmake cmake -S . -B $(WASM) $(CMAKE_COMMON) -DEIGENWORK_BUILD_TESTS=OFF \
	    -DEIGENWORK_BUILD_BENCH=OFF >/dev/null && cmake --build $(WASM) -j$(JOBS) --target eigenwork_web'

build: native web

test: build
	@$(STEP) 7/7 "run the tests: native, WASM under node, browser end-to-end" "$(T_TESTS)" \
	  bash scripts/run-tests.sh $(NATIVE) $(WASM)

test-native: native
	ctest --test-dir $(NATIVE) --output-on-failure -j$(JOBS)

test-wasm: web
	ctest --test-dir $(WASM) --output-on-failure

test-e2e: web
	cd tests/e2e && node --test

run: web-app
	python3 web/serve.py --dir build/web --port $(PORT)

desktop: native
	$(NATIVE)/bin/eigenwork

# The settings reference of docs/schema.md, from the study types' schemas (a test checks it).
docs: native
	$(NATIVE)/bin/ew_update_docs docs/schema.md

validate: native
	python3 scripts/validate.py --bin $(NATIVE)/bin/eigenwork-headless

bench: native web
	@bash scripts/run-bench.sh $(NATIVE) $(WASM)

clean:
	rm -rf build
