# Convenience front end to CMake; README's quick start uses `make demo` and
# `make check`. Both install missing Debian packages first (as root).
JOBS ?= 2
BUILD ?= build
ASAN_BUILD ?= build-asan

.PHONY: deps build demo check test asan clean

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

check: test asan

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)

# Installing (docs/install.md): PREFIX is free, the installed tree relocatable.
PREFIX ?= /usr/local
.PHONY: install deb
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The Debian package, $(BUILD)/glidesim_VERSION_ARCH.deb
deb: build
	cd $(BUILD) && cpack -G DEB
