# Convenience front end to CMake; README's quick start uses `make demo` and
# `make check`. Both install missing Debian packages first (as root).
JOBS ?= 2
BUILD ?= build
ASAN_BUILD ?= build-asan
# clang: ASan + UBSan with float-cast-overflow, and the libFuzzer harnesses
CLANG_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 300

.PHONY: deps build demo check test asan clang-check fuzz-build fuzz clean

deps:
	@bash .ci/install-deps

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLIDESIM_WERROR=ON >/dev/null
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/glidesim render scenes/demo.yaml

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DGLIDESIM_SANITIZE=ON -DGLIDESIM_WERROR=ON >/dev/null
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS) -L sanitize

# The clang build: every sanitize-labelled test again under clang's UBSan
# (which, unlike GCC's, checks float -> int casts) and ASan, the fuzz
# regression inputs, and a short run of each fuzz harness (label fuzz).
fuzz-build: deps
	CC=clang cmake -S . -B $(CLANG_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g" \
	  -DGLIDESIM_FUZZ=ON -DGLIDESIM_WERROR=ON >/dev/null
	cmake --build $(CLANG_BUILD) -j $(JOBS)

clang-check: fuzz-build
	cd $(CLANG_BUILD) && ctest --output-on-failure -j $(JOBS) -L 'sanitize|fuzz'

# Each harness for FUZZ_SECONDS (default 300) on its corpus; crashes land in
# $(CLANG_BUILD)/fuzz-artifacts/ (copy them to tests/fuzz/<target>/ once fixed).
fuzz: fuzz-build
	cd $(CLANG_BUILD) && GS_FUZZ_SECONDS=$(FUZZ_SECONDS) ctest --output-on-failure -j $(JOBS) -L fuzz \
	  --timeout $$(( $(FUZZ_SECONDS) + 600 )); status=$$?; ls fuzz-artifacts 2>/dev/null; exit $$status

check: test asan clang-check

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(CLANG_BUILD)

# Installing (docs/install.md): PREFIX is free, the installed tree relocatable.
PREFIX ?= /usr/local
.PHONY: install deb
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The Debian package, $(BUILD)/glidesim_VERSION_ARCH.deb
deb: build
	cd $(BUILD) && cpack -G DEB
