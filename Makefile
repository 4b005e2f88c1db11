# chores: make setup | run | test | bench | evaluate | repl
# Every target sets up what is missing first; nothing needs to be on PATH beforehand.
SHELL := /bin/bash
.DEFAULT_GOAL := run
ROOT := $(CURDIR)
VENV := $(ROOT)/.venv
PY := $(VENV)/bin/python
# Read after setup has run (recursive variables are expanded when a recipe runs).
SWIPL = $(shell cat $(ROOT)/.deps/swipl.path)
SWI_HOME = $(shell $(SWIPL) --dump-runtime-variables | sed -n 's/^PLBASE="\(.*\)";$$/\1/p')
RUN_ENV = PATH="$(dir $(SWIPL)):$(VENV)/bin:$$PATH" SWI_HOME_DIR="$(SWI_HOME)" PYTHONPATH="$(ROOT)/python"

# make evaluate: the paper's evaluation (not part of make test; see the README for its
# duration). A short run: make evaluate EVAL_SEEDS=0-3
EVAL_SEEDS ?= 0-49
EVAL_PERSONS ?= alice,bob
EVAL_JOBS ?= $(shell nproc)
EVAL_PASTA_SEED ?= 1
EVAL_PASTA_FAULTS ?= none
# EVAL_PASTA_TRIALS=0-19 adds boil_pasta trials; EVAL_TRANSFORM_PERSONS='alice,bob;alice'
# the table set for each group with the default transformations and without
EVAL_PASTA_TRIALS ?=
EVAL_TRANSFORM_PERSONS ?=
EVAL_TRANSFORM_SEEDS ?= 0-19
# EVAL_RESUME=1 keeps the trials already in build/evaluation/ (chores trials --resume)
EVAL_RESUME ?=

.PHONY: setup run test bench evaluate repl clean
setup:
	@bash scripts/setup_swipl.sh >/dev/null
	@bash scripts/setup_graphviz.sh >/dev/null
	@bash scripts/setup_venv.sh

run: setup
	@$(RUN_ENV) $(PY) -m executor run 'set_the_table([alice])' --seed 1

test: setup
	@$(RUN_ENV) $(PY) scripts/run_tests.py

bench: setup
	@$(RUN_ENV) $(PY) scripts/run_benchmarks.py

evaluate: setup
	@$(RUN_ENV) $(PY) scripts/evaluate.py --seeds '$(EVAL_SEEDS)' --persons '$(EVAL_PERSONS)' \
		--jobs '$(EVAL_JOBS)' --pasta-seed '$(EVAL_PASTA_SEED)' --pasta-faults '$(EVAL_PASTA_FAULTS)' \
		--pasta-trials '$(EVAL_PASTA_TRIALS)' --transform-persons '$(EVAL_TRANSFORM_PERSONS)' \
		--transform-seeds '$(EVAL_TRANSFORM_SEEDS)' $(if $(EVAL_RESUME),--resume)

repl: setup
	@$(RUN_ENV) $(SWIPL) prolog/kb.pl

clean:
	rm -rf $(VENV) .deps .pytest_cache
