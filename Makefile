# graspsym: `make lectures` builds the lecture PDFs, `make test` runs every test.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg

.PHONY: lectures test check-lectures notebooks bench tex clean site slides check-site site-tools probe-inputs

$(BIN)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e ".[test,pdf,crosscheck,site]"
	touch $@

tex:
	@bash tools/ensure-tex.sh

lectures: $(BIN)/.installed tex
	$(BIN)/graspsym lectures

check-lectures: $(BIN)/.installed tex
	$(BIN)/graspsym lectures --check

site-tools:
	@bash tools/ensure-site.sh

# the course website (student and instructor) and every lecture's slides, into site/_build/
site: $(BIN)/.installed site-tools
	$(BIN)/graspsym site --variant student
	$(BIN)/graspsym site --variant instructor
	$(BIN)/graspsym slides notebooks/[0-9][0-9]_*.ipynb

check-site: site
	$(BIN)/python -m pytest -p no:nbval -p no:doctest -o addopts="" tests/site -v

test: $(BIN)/.installed
	$(BIN)/python -m pytest -n 2 --dist loadfile   # two workers, one file (notebook) per worker

# hostile input into every public callable (about 80 s; not part of `make test`): no payload may run;
# the summary lists the errors from inside Python/SymPy and those that do not name the argument
probe-inputs: $(BIN)/.installed
	$(BIN)/python tools/probe_inputs/probe.py

notebooks: $(BIN)/.installed
	$(BIN)/python tools/run_notebooks.py

bench: $(BIN)/.installed
	$(BIN)/python benchmarks/run.py
	$(BIN)/python benchmarks/notebooks.py

clean:
	rm -rf lectures/build lectures/*.pdf site/_build
