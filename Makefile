# Two commands on a fresh machine: `make demo` (the simulated campaign) and `make test` (the whole suite).
# `make check` is the fast loop while developing: lint and the tests not marked `integration`.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: demo test check lint bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[all,dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/marvin campaign $(ARGS)

test: $(STAMP)
	$(PY) -m pytest -q $(ARGS)

check: lint
	$(PY) -m pytest -q -m "not integration and not slow" --hypothesis-profile=check $(ARGS)

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

bench: $(STAMP)
	for script in bench/*.py; do $(PY) $$script || exit 1; done

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache

# The apf, tracker and gateway services and their pure-core tests on arm64 under qemu-user emulation, in a
# Debian bookworm root kept under build/arm64 (needs root; the first run builds that root).
.PHONY: check-arm64
check-arm64:
	tools/check_arm64.sh

# Every image's binary wheels (docker-bake.hcl's EXTRA values together) at constraints.txt's versions, for one
# platform and the images' Python, into wheelhouse/linux-<arch>-py<version>/, the folder the Dockerfile installs
# from: made on a machine with a package index, then carried to a lab that builds with none. PYTHON_VERSION is
# the base image's Python (3.12 for the official python image, 3.11 for Debian bookworm's own).
PLATFORM ?= linux/amd64
PYTHON_VERSION ?= 3.12
# glibc 2.36 (Debian bookworm): every manylinux tag up to it runs in the images.
GLIBC_MINOR ?= 36
WHEEL_ARCH = $(if $(filter linux/arm64,$(PLATFORM)),aarch64,x86_64)
IMAGE_EXTRAS = $(shell sed -n 's/.*EXTRA *= *"\([^"]*\)".*/\1/p' docker-bake.hcl | paste -sd, -)
WHEELHOUSE = wheelhouse/$(subst /,-,$(PLATFORM))-py$(PYTHON_VERSION)

.PHONY: wheelhouse test-docker
wheelhouse: $(STAMP)
	mkdir -p $(WHEELHOUSE)
	$(PY) -m pip download --disable-pip-version-check --only-binary=:all: --dest $(WHEELHOUSE) \
		--python-version $(PYTHON_VERSION) --platform manylinux2014_$(WHEEL_ARCH) \
		$(foreach minor,$(shell seq 17 $(GLIBC_MINOR)),--platform manylinux_2_$(minor)_$(WHEEL_ARCH)) \
		--constraint constraints.txt '.[$(IMAGE_EXTRAS)]' setuptools
	rm -f $(WHEELHOUSE)/marvin_z-*

# The container suite (tests/docker, marked `docker`): a local base image from Debian's packages, every image
# built from the Dockerfile on it, and the stacks flown in containers. Needs root (it starts dockerd, and
# installs Debian's docker.io when absent) or a running engine; it skips with the reason otherwise. Not part
# of `make test`: it builds images and flies a campaign at real time.
test-docker: $(STAMP)
	$(PY) -m pytest -q -m docker tests/docker $(ARGS)
