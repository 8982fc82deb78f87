# The two commands of the README: `make study` and `make test`. Both set up .venv first.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= 2
CONFIG ?= config.yaml
# the rules call the `graspstudy` command installed in .venv
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: study test test-fast smoke lint format unlock bench profile docs clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# requirements.lock pins every package (pip freeze of a tested install); pyproject pins the direct ones.
$(STAMP): $(BIN)/python pyproject.toml requirements.lock
	$(BIN)/pip install --quiet --no-cache-dir -c requirements.lock -e '.[test]'
	touch $@

# ARGS: more Snakemake options, e.g. ARGS=--dry-run (the default profile reruns incomplete jobs)
study: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile $(CONFIG) $(ARGS)
	$(BIN)/snakemake --cores $(CORES) --configfile $(CONFIG) --report "$$($(BIN)/python -c \
	  'import sys, yaml; print((yaml.safe_load(open(sys.argv[1])) or {}).get("results", "results"))' \
	  '$(CONFIG)')/report.html"

smoke: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile tests/smoke.yaml $(ARGS)

# everything, as CI runs it (the 15 slowest tests are listed at the end)
test: $(STAMP)
	$(BIN)/python -m pytest

# the edit-test loop: everything but the Snakemake and SLURM runs (marked `workflow`)
test-fast: $(STAMP)
	$(BIN)/python -m pytest -m "not workflow"

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/lint-imports
	$(BIN)/snakemake --lint

format: $(STAMP)
	$(BIN)/ruff format .

# after a crash or kill: release Snakemake's lock (then `make study` resumes)
unlock: $(STAMP)
	$(BIN)/snakemake --unlock --configfile $(CONFIG)

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_solvers.py

# job-seconds and peak memory per stage of the last run (BEFORE=other/results/benchmarks beside it)
profile: $(STAMP)
	$(BIN)/python benchmarks/profile_study.py results/benchmarks $(if $(BEFORE),--before $(BEFORE))

# README.md and docs/ rendered from the named runs (docs/runs) and graspstudy --help;
# a run's tables in first: make docs SNAPSHOT="NAME RESULTS" CONFIG="its config files"
# COST="--wall S --cpu S" (docs/contributing.md)
docs: $(STAMP)
	$(BIN)/graspstudy docs $(if $(SNAPSHOT),--snapshot $(SNAPSHOT) --config $(CONFIG) $(COST))

clean:
	rm -rf results .snakemake
