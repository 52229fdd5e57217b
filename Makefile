# The two commands of the README: `make run` (the default pipeline) and `make test`.
VENV ?= .venv
PY := $(VENV)/bin/python
CORES ?= 2
# Rules call `python`, `lmp` and `snakemake` of the virtual environment, as if it were activated.
export PATH := $(abspath $(VENV))/bin:$(PATH)

.PHONY: run test report docs bench

$(VENV)/.installed: requirements.txt pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

run: $(VENV)/.installed
	$(VENV)/bin/snakemake --cores $(CORES)

# the README's default-run numbers and figures (docs/default_run/), from the default run's results
docs: $(VENV)/.installed
	$(VENV)/bin/snakemake --cores $(CORES) docs

report: $(VENV)/.installed
	$(VENV)/bin/snakemake --cores $(CORES) --report results/report/snakemake_report.html

test: $(VENV)/.installed
	$(PY) -m pytest

bench: $(VENV)/.installed
	$(PY) benchmarks/continuum_speed.py
	$(PY) benchmarks/continuum_oneway.py
	$(PY) benchmarks/continuum_sweep.py
	$(PY) benchmarks/stability.py
	$(PY) -m benchmarks.dem_throughput --time 8 --parallel --repeats 3
