# Every target sets up what it needs: on a fresh machine `make lab` and `make test` are enough.
SHELL := /bin/bash
VENV := .venv
BIN := $(VENV)/bin
CONSTRAINTS := requirements/constraints.txt
# mkdocs-jupyter >= 0.27 needs Python >= 3.12; take the first such interpreter found.
PYTHON ?= $(shell for p in python3.13 python3.12 python3 $(HOME)/.pyenv/versions/3.1[2-9]*/bin/python3; do \
	$$p -c 'import sys; sys.exit(sys.version_info < (3, 12))' 2>/dev/null && { echo $$p; break; }; done)
PORT ?= 8888
PYTEST_WORKERS ?= 2
HUB_PORT ?= 8000
HUB_PROXY := hub/node_modules/.package-lock.json

.PHONY: help env system-deps lab hub students test test-fast bench docs site lint lock clean

help:
	@echo "make lab    - set up .venv and open the notebooks in JupyterLab (127.0.0.1, token on)"
	@echo "make hub    - a local JupyterHub for a class (127.0.0.1:$(HUB_PORT)); prints the password and link"
	@echo "make students - the branch students: the course without solutions/, for the hub's link"
	@echo "make test   - set up .venv and run every test (doctests, notebooks, browser, site)"
	@echo "make bench  - benchmarks against SciPy, printed as ratios"
	@echo "make docs   - serve the reference site with live reload on 127.0.0.1"
	@echo "make site   - build the reference site into site/, the Danish edition into site/da/"
	@echo "make lock   - re-pin requirements/constraints.txt to what is installed"

# The environment is rebuilt when the project's dependencies or their pins change. uv installs
# and byte-compiles the pinned set in half pip's time, on both cores (26 s against 59 s here).
# Compiled at install, not on first import: where PYTHONDONTWRITEBYTECODE is set, every process
# (each kernel, each server) would compile all it imports again. uv reads no pip.conf: behind
# a package mirror of your own, set UV_INDEX_URL. Should uv fail, pip installs the same set.
$(BIN)/.installed: pyproject.toml $(CONSTRAINTS)
	@test -n "$(PYTHON)" || { echo "error: no Python >= 3.12 found (set PYTHON=...)"; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c $(CONSTRAINTS) uv
	$(BIN)/uv pip install --quiet --compile-bytecode --python $(BIN)/python -c $(CONSTRAINTS) \
	  -e ".[dev]" || $(BIN)/python -m pip install --quiet -c $(CONSTRAINTS) -e ".[dev]"
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 >/dev/null
	touch $@

# JupyterLab's settings for presenting (the slide view's text size), beside JupyterLab itself.
LAB_OVERRIDES := $(VENV)/share/jupyter/lab/settings/overrides.d/cubic-curves.json
$(LAB_OVERRIDES): .jupyter/lab/settings/overrides.d/cubic-curves.json $(BIN)/.installed
	install -D -m 644 $< $@

env: $(BIN)/.installed $(LAB_OVERRIDES)

# Browser tests need Debian's Chromium, the figures' math tests Debian's Node.js (node --test);
# install them when we may (root), else say how.
system-deps:
	@command -v chromium >/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; \
	  else echo "error: browser tests need Chromium: sudo apt-get install chromium"; exit 1; fi; }
	@command -v node >/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs >/dev/null; \
	  else echo "error: the figures' tests need Node.js: sudo apt-get install nodejs"; exit 1; fi; }

lab: env
	$(BIN)/jupyter lab --notebook-dir=notebooks --ip=127.0.0.1 --port=$(PORT) \
	  $(if $(filter 0,$(shell id -u)),--allow-root) --ServerApp.open_browser=False

# Branch coverage where sys.monitoring measures it (Python >= 3.14; pyproject.toml says why).
BRANCHES := import sys; print("--cov-branch" if sys.version_info >= (3, 14) else "")
test: env system-deps $(HUB_PROXY)
	$(BIN)/python -m pytest -n $(PYTEST_WORKERS) --dist loadgroup --cov --cov-report=term \
	  $$($(BIN)/python -c '$(BRANCHES)')

# The hub's proxy, configurable-http-proxy, comes from npm into hub/node_modules (pinned by
# hub/package-lock.json). Only `make hub` and the hub's tests need Node.js (>= 18); `make lab` never.
$(HUB_PROXY): hub/package.json hub/package-lock.json
	@command -v npm >/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm >/dev/null; \
	  else echo "error: make hub needs Node.js >= 18 and npm: sudo apt-get install nodejs npm"; exit 1; fi; }
	npm ci --prefix hub --no-audit --no-fund --loglevel=error

# Ctrl-C stops the hub, every student's server and kernel. HUB_PASSWORD, HUB_DIR, HUB_REPO and
# HUB_BRANCH are read from the environment (hub/launch.py says how).
hub: env $(HUB_PROXY)
	HUB_PORT=$(HUB_PORT) $(BIN)/python hub/launch.py

# The course without solutions/ as the branch students, for the students' nbgitpuller link
# (HUB_BRANCH=students); git and Python's standard library, no .venv. RELEASE="01 02" adds
# those solutions after their deadline (hub/students.py says how).
students:
	$(or $(PYTHON),python3) hub/students.py $(if $(RELEASE),--release $(RELEASE))

# The quick loop while editing: no browser, no notebooks.
test-fast: env
	$(BIN)/python -m pytest -m "not browser" --ignore=tests/notebooks

bench: env
	$(BIN)/python benchmarks/run.py

docs: env
	$(BIN)/mkdocs serve --dev-addr 127.0.0.1:8000

# English into site/, then Danish into site/da (the English build empties site/ first).
site: env
	$(BIN)/mkdocs build --strict
	$(BIN)/mkdocs build --strict -f mkdocs.da.yml

lint: env
	$(BIN)/ruff check src tests benchmarks docs/hooks
	$(BIN)/ruff format --check src tests benchmarks docs/hooks

lock: env
	$(BIN)/python -m pip freeze --exclude-editable | grep -v '^cubic' > $(CONSTRAINTS)

clean:
	rm -rf $(VENV) site .cache .pytest_cache .coverage .hypothesis
