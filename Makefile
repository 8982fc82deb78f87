# The two commands of the README: `make study` and `make test`. Both set up .venv first.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= 2
CONFIG ?= config.yaml
# the rules call the `graspstudy` command installed in .venv
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: study test smoke lint bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# requirements.lock pins every package (pip freeze of a tested install); pyproject pins the direct ones.
$(STAMP): $(BIN)/python pyproject.toml requirements.lock
	$(BIN)/pip install --quiet -c requirements.lock -e '.[test]'
	touch $@

study: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile $(CONFIG)
	$(BIN)/snakemake --cores $(CORES) --configfile $(CONFIG) --report results/report.html

smoke: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile tests/smoke.yaml

test: $(STAMP)
	$(BIN)/python -m pytest

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/snakemake --lint

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_solvers.py

clean:
	rm -rf results .snakemake
