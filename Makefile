# gearheat: the two commands a fresh clone needs are `make run` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run test lint install browser clean

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "gearheat needs Python >= 3.11")'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	$(BIN)/python -m thermal_core.solver.warm
	@touch $(STAMP)

install: $(STAMP)

# The main job: GA over ratio, stage angle, module and oil volume of the shipped VW ID.3,
# every design simulated over the WLTC; prints the path of the Pareto report.
RUN_DIR ?= results/optimize_quick

run: $(STAMP)
	rm -rf $(RUN_DIR)
	$(BIN)/gearheat optimize --base vw_id3 --preset quick --workers 2 --out $(RUN_DIR)

lint: $(STAMP)
	$(BIN)/ruff check .

# Headless Chromium for the browser test of the report: installed with apt-get where it is
# missing and apt-get runs as root (CI, a fresh machine); elsewhere the test is skipped.
browser:
	@command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 || { \
	  if command -v apt-get >/dev/null 2>&1 && [ "$$(id -u)" = 0 ]; then \
	    echo "make browser: installing chromium (apt-get)"; \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) \
	      >/dev/null 2>&1 || echo "make browser: apt-get install chromium failed"; \
	  else \
	    echo "make browser: no chromium and no apt-get as root: the browser test is skipped"; \
	  fi; }

# The suite on two processes (pytest-xdist): the tests are independent and write only to
# temporary directories; `pytest` alone runs it on one.
test: lint browser
	$(BIN)/python -m pytest -n 2

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
