# robogen: verified symbolic model generation for serial robot manipulators.
# `make demo` and `make test` bootstrap everything they need (.venv/).

PYTHON    ?= python3
VENV      := .venv
PY        := $(VENV)/bin/python
STAMP     := $(VENV)/.installed
export PYTHONHASHSEED := 0

ROBOTS    := $(sort $(wildcard robots/*.yaml))

SCENARIOS := $(sort $(wildcard scenarios/*/*.yaml))
# make sim runs this many scenarios at once (one process each)
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
# the test suite on every core (pytest-xdist); tests sharing one build stay on one worker
PYTEST    := $(PY) -m pytest -q -n auto --dist loadgroup

.PHONY: demo test test-fast venv clean regenerate check-generated bench sim sweeps fmu

venv: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)  ## regenerate the thesis arm, build the harness, run the long free PID scenario
	$(PY) -m generator describe robots/enp3dof.yaml
	$(PY) -m generator ik robots/enp3dof.yaml --xyz=0.2,0.4,0.7 --all
	$(PY) -m generator gains robots/enp3dof.yaml --controller pid --omega 50
	$(PY) -m generator regenerate robots/enp3dof.yaml --out generated
	$(PY) -m generator sim scenarios/thesis/pid_long_free.yaml --out results/demo --animate
	@echo "figures, arm.gif and summary.json in results/demo/"

fmu: $(STAMP)  ## an FMI 2.0 co-simulation FMU of the long free PID scenario: results/pid_long_free.fmu
	$(PY) -m generator fmu scenarios/thesis/pid_long_free.yaml --out results/pid_long_free.fmu

sim: $(STAMP)  ## every scenario; results/summary.md lists them with their figures; the thesis arm identified
	$(PY) -m generator sim $(SCENARIOS) --out results --table --jobs $(JOBS)
	$(PY) -m generator identify robots/enp3dof.yaml --log results/enp3dof_excitation/log.csv \
	  --validation results/enp3dof_validation/log.csv --out results/identified_enp3dof

# the robustness study of scenarios/sweeps/ (README, "Sweeps and Monte Carlo")
SWEEP_CONTROLLERS := pd pid ctc

sweeps: $(STAMP)  ## PD, PID and CTC against omega x payload and inertial errors: results/sweeps/
	for c in $(SWEEP_CONTROLLERS); do \
	  $(PY) -m generator sweep scenarios/sweeps/$${c}_payload.yaml --vary controller.omega=100:1500:8 \
	    --vary payload.mass=0:1.2:3 --out results/sweeps/$${c}_omega_payload || exit 1; \
	  $(PY) -m generator sweep scenarios/sweeps/$${c}_payload.yaml --samples 12 --seed 0 --spread 0.2 \
	    --out results/sweeps/$${c}_inertia || exit 1; \
	done

test: $(STAMP)  ## the whole test suite, slow symbolic checks included, on every core
	$(PYTEST) tests

test-fast: $(STAMP)
	$(PYTEST) tests -m "not slow"

regenerate: $(STAMP)  ## derive, check and emit C for every robot into generated/
	$(PY) -m generator regenerate $(ROBOTS) --out generated --prune

check-generated: regenerate  ## fail if generated/ is not what the generator produces now
	@test -z "$$(git status --porcelain -- generated/)" || \
	  { git status --short -- generated/; echo "generated/ is stale: run 'make regenerate' and commit"; exit 1; }

BENCH_STAMP := $(VENV)/.bench-installed

$(BENCH_STAMP): $(STAMP) pyproject.toml
	$(PY) -m pip install --quiet -e '.[test,bench]'
	touch $(BENCH_STAMP)

bench: $(BENCH_STAMP)  ## all benchmarks, printed and written to benchmarks/RESULTS.md (see benchmarks/)
	$(PY) benchmarks/run_all.py

clean:
	rm -rf build results .pytest_cache
