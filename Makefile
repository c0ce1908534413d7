# robogen: verified symbolic model generation for serial robot manipulators.
# `make demo` and `make test` bootstrap everything they need (.venv/).

PYTHON    ?= python3
VENV      := .venv
PY        := $(VENV)/bin/python
STAMP     := $(VENV)/.installed
export PYTHONHASHSEED := 0

.PHONY: demo test test-fast venv clean

venv: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)  ## describe the thesis arm, evaluate FK/J/IK at the thesis points
	$(PY) -m generator describe robots/enp3dof.yaml
	$(PY) -m generator ik robots/enp3dof.yaml --xyz=0.2,0.4,0.7 --all
	$(PY) -m generator ik robots/enp3dof.yaml --xyz=0.4,0.2,1 --all
	$(PY) -m generator ik robots/enp3dof.yaml --xyz=-0.4,-0.1,1 --all
	$(PY) -m generator ik robots/enp3dof.yaml --xyz=-0.5,0.1,0.7 --all

test: $(STAMP)  ## the whole test suite, slow symbolic checks included
	$(PY) -m pytest -q tests

test-fast: $(STAMP)
	$(PY) -m pytest -q tests -m "not slow"

clean:
	rm -rf build results .pytest_cache
