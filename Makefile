# Quick start:  make lab   (open the tutorial)   |   make test   (run every check)
# Both create .venv on first use and install igltut with its test extra.

PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
STAMP   = $(VENV)/.igltut-installed
NBVAL   = --nbval --nbval-sanitize-with notebooks/sanitize.cfg --nbval-current-env

.PHONY: lab test unit notebooks browser execute binder-check bench html clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

# JupyterLab on localhost with token authentication (Jupyter's default). Jupyter
# refuses to start as root without --allow-root; containers and CI runners often
# are root, so it is passed then. LAB_PORT / LAB_ARGS override the port and add
# options (tests/test_make_lab.py runs this very recipe, read with make -n).
LAB_PORT ?= 8888
LAB_ARGS ?=
ALLOW_ROOT = $(if $(filter 0,$(shell id -u)),--allow-root)
lab: $(STAMP)
	$(VENV)/bin/jupyter lab --ip=127.0.0.1 --port=$(LAB_PORT) --notebook-dir=notebooks $(ALLOW_ROOT) $(LAB_ARGS)

# The whole suite: unit tests, chapter notebooks under strict nbval, browser
# tests (they run whenever /usr/bin/chromium exists, and must under CI=true),
# then the Binder environment check.
test: $(STAMP)
	$(PY) -m pytest tests notebooks/*.ipynb $(NBVAL) -p no:cacheprovider
	$(MAKE) binder-check

unit: $(STAMP)
	$(PY) -m pytest tests --ignore=tests/browser

notebooks: $(STAMP)
	$(PY) -m pytest notebooks/*.ipynb $(NBVAL)

browser: $(STAMP)
	$(PY) -m pytest tests/browser

# Re-execute the chapter notebooks in place so that their stored outputs are
# what the code prints now (run after any change to igltut, then commit).
execute: $(STAMP)
	$(PY) tools/execute_notebooks.py notebooks/*.ipynb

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
