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
