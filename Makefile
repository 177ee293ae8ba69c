# cogplan: `make demo` runs the main job, `make test` the whole suite; both install first.
# EXTRAS: the extras installed with it; `make test EXTRAS=test,ros2` adds ROS 2 (its tests are skipped without it).
PYTHON ?= $(shell command -v python3.11 || command -v python3)
EXTRAS ?= test
VENV   := .venv
BIN    := $(VENV)/bin
comma  := ,
STAMP  := $(VENV)/.installed-$(subst $(comma),-,$(EXTRAS))
DEMO_COMMAND := Pick up the red cup and place it on the table

.PHONY: install demo test trees bench clean

$(BIN)/python:
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null || \
		{ echo "cogplan needs Python 3.11 or newer (found: $(PYTHON)); run make PYTHON=/path/to/python3.11"; exit 1; }
	$(PYTHON) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[$(EXTRAS)]'
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/cogplan plan "$(DEMO_COMMAND)"
	$(BIN)/cogplan run "$(DEMO_COMMAND)" --record demo.gif

test: $(STAMP)
	$(BIN)/python -m pytest -q -n auto

trees: $(STAMP)
	$(BIN)/python -m cogplan.examples trees

bench: $(STAMP)
	$(BIN)/cogplan bench all

clean:
	rm -rf $(VENV) build *.egg-info src/*.egg-info .pytest_cache
