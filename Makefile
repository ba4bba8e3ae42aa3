# Quick start:  make lab   (open the tutorial)   |   make check   (the inner loop, < 2 min)
#               make test  (every check: also the browser, the slow tests and Binder)
# All create .venv on first use and install igltut with its test extra.

PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
STAMP   = $(VENV)/.igltut-installed
CHAPTERS = $(wildcard notebooks/chapter*.ipynb)
NBVAL   = --nbval --nbval-sanitize-with notebooks/sanitize.cfg --nbval-current-env
# Notebooks are checked as they are stored: widget state, no HTML fallback
# (igltut/viewer/config.py), whatever front end the terminal belongs to.
PYTEST  = IGLTUT_FALLBACK=none $(PY) -m pytest -p no:cacheprovider
# pytest-xdist: one worker per core; a file (a notebook's cells, a module's
# fixtures) stays on one worker.
JOBS   ?= auto
XDIST   = -n $(JOBS) --dist loadfile

.PHONY: help lab notebook check lint test unit notebooks browser execute binder-check bench html clean

help:
	@echo "make lab       JupyterLab on notebooks/, opened on chapter 0 (localhost, token; LAB_PORT=... to choose the port)"
	@echo "make notebook  the same in Notebook 7"
	@echo "make check     lint + unit tests + strict nbval of every chapter, in parallel, no browser (< 2 min)"
	@echo "make lint      ruff and mypy on igltut/"
	@echo "make test      everything: unit (slow ones too) + nbval, then the browser suite, then Binder"
	@echo "make unit | notebooks | browser   one part of make test"
	@echo "make execute   re-run the chapters in place (byte for byte reproducible), then commit them"
	@echo "make html | bench | binder-check | clean"

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

# JupyterLab on localhost with token authentication (Jupyter's default). Jupyter
# refuses to start as root without --allow-root; containers and CI runners often
# are root, so it is passed then. LAB_PORT sets the port (default: Jupyter's,
# 8888 or the next free one), LAB_ARGS adds options (tests/test_make_lab.py and
# tests/browser/test_browser_newcomer.py run this very recipe, read with make -n).
# `make notebook` is the same server with Notebook 7's interface.
#
# Trust: JupyterLab and Notebook 7 show a notebook's stored widget views (the 3-D
# views) only if the notebook is trusted, i.e. signed in this user's Jupyter data
# directory; a file that came with a clone is not, and shows text summaries
# instead. So both targets first sign the tutorial's own chapters (the ones git
# tracks; any other notebook keeps whatever trust it had). The first screen is
# chapter 0, and the JupyterLab settings defaults in binder/overrides.json (no
# "get notified about Jupyter news?" prompt over the views) go into the venv.
LAB_PORT ?=
LAB_ARGS ?=
ALLOW_ROOT = $(if $(filter 0,$(shell id -u)),--allow-root)
TUTORIAL_NOTEBOOKS = $(or $(wildcard $(shell git ls-files 'notebooks/chapter*.ipynb' 2>/dev/null)),$(CHAPTERS))
LAB_OVERRIDES = $(VENV)/share/jupyter/lab/settings/overrides.json
SERVE = --ip=127.0.0.1 $(if $(LAB_PORT),--port=$(LAB_PORT)) --notebook-dir=notebooks $(ALLOW_ROOT)

$(LAB_OVERRIDES): binder/overrides.json $(STAMP)
	mkdir -p $(dir $@) && cp binder/overrides.json $@

lab: $(STAMP) $(LAB_OVERRIDES)
	$(VENV)/bin/jupyter trust $(TUTORIAL_NOTEBOOKS)
	$(VENV)/bin/jupyter lab $(SERVE) --LabApp.default_url=/lab/tree/chapter0.ipynb $(LAB_ARGS)

notebook: $(STAMP) $(LAB_OVERRIDES)
	$(VENV)/bin/jupyter trust $(TUTORIAL_NOTEBOOKS)
	$(VENV)/bin/jupyter notebook $(SERVE) --JupyterNotebookApp.default_url=/notebooks/chapter0.ipynb $(LAB_ARGS)

# The inner loop: the linters, unit tests (neither slow nor browser) and every
# chapter under strict nbval, on all cores.
check: lint
	$(PYTEST) $(XDIST) -m "not slow and not browser" tests --ignore=tests/browser $(CHAPTERS) $(NBVAL)

# The whole suite: the linters, unit tests (slow ones too) and the chapters under strict
# nbval in parallel; then the browser tests, a file per worker on BROWSER_JOBS workers
# (each its own Jupyter server and Chromium; the suite mostly waits on the page, so two
# workers on two cores take 16 minutes where one takes 22; they run whenever
# /usr/bin/chromium exists, and must under CI=true); then the Binder environment check.
# Any non-zero pytest exit fails, 5 (nothing collected) included.
BROWSER_JOBS ?= 2
test: lint
	$(PYTEST) $(XDIST) tests --ignore=tests/browser $(CHAPTERS) $(NBVAL)
	$(PYTEST) -n $(BROWSER_JOBS) --dist loadfile tests/browser
	$(MAKE) binder-check

# ruff (rules in pyproject.toml [tool.ruff]) and mypy ([tool.mypy]) on igltut/
lint: $(STAMP)
	$(VENV)/bin/ruff check igltut
	$(VENV)/bin/mypy

unit: $(STAMP)
	$(PYTEST) $(XDIST) tests --ignore=tests/browser

notebooks: $(STAMP)
	$(PYTEST) $(XDIST) $(CHAPTERS) $(NBVAL)

browser: $(STAMP)
	$(PYTEST) -n $(BROWSER_JOBS) --dist loadfile tests/browser

# Re-execute the chapter notebooks in place so that their stored outputs are
# what the code prints now (run after any change to igltut, then commit).
execute: $(STAMP)
	$(PY) tools/execute_notebooks.py $(CHAPTERS)

# A fresh virtual environment from binder/ alone must run chapter 1 under nbval.
binder-check:
	bash binder/check.sh

# Speed and size figures (printed, never asserted).
bench: $(STAMP)
	for script in bench/bench_*.py; do $(PY) $$script || exit 1; done

html: $(STAMP)
	$(PY) -m igltut.site notebooks build/site

clean:
	rm -rf build .pytest_cache
