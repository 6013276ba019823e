# eigenwork: `make run` serves the browser workbench, `make test` runs every test. Both install
# what is missing first (scripts/install-deps.sh, as root through apt-get).
SHELL := /bin/bash
NATIVE := build/native
WASM := build/wasm
JOBS ?= $(shell nproc)
PORT ?= 8080
export NODE_PATH := /usr/share/nodejs

.PHONY: all deps build native web test test-native test-wasm test-e2e run desktop validate bench clean

all: build

deps:
	@bash scripts/install-deps.sh

native: deps
	@cmake -S . -B $(NATIVE) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(NATIVE) -j$(JOBS)

web: deps
	@bash scripts/build-wasm-deps.sh
	@emcmake cmake -S . -B $(WASM) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(WASM) -j$(JOBS)

build: native web

test: build
	@bash scripts/run-tests.sh $(NATIVE) $(WASM)

test-native: native
	ctest --test-dir $(NATIVE) --output-on-failure -j$(JOBS)

test-wasm: web
	ctest --test-dir $(WASM) --output-on-failure

test-e2e: web
	cd tests/e2e && node --test

run: web
	python3 web/serve.py --dir build/web --port $(PORT)

desktop: native
	$(NATIVE)/bin/eigenwork

validate: native
	python3 scripts/validate.py --bin $(NATIVE)/bin/eigenwork-headless

bench: native web
	@bash scripts/run-bench.sh $(NATIVE) $(WASM)

clean:
	rm -rf build
