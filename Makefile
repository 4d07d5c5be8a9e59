# glpose's front door: `make demo` and `make test` work on a fresh machine (they set up .venv
# first), and need no activated environment. See README.md, "Quick start".
#
#   make install   create or refresh .venv (tools/setup_env.sh: Mesa's EGL when missing, then
#                  pip install ".[test]"); done by the others when needed
#   make demo      the main job on the embedded default data: .venv/bin/glpose demo $(ARGS)
#   make test      lint (ruff check .) and the test suite (python -m pytest -q $(ARGS))
#   make clean     remove .venv and the build and cache folders (not glpose-demo/)
#
# .venv is refreshed when it is missing or when pyproject.toml, the setup script or any file
# that goes into the package is newer than its stamp: the install is not editable, so the
# glpose in .venv is always this checkout's.

PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.glpose-installed
ARGS ?=
PACKAGE_FILES := $(shell find glpose assets shaders -type f ! -name '*.pyc' ! -path '*/__pycache__/*' 2>/dev/null)

.PHONY: install demo test clean

install: $(STAMP)

$(STAMP): pyproject.toml tools/setup_env.sh $(PACKAGE_FILES)
	PYTHON="$(PYTHON)" VENV="$(VENV)" bash tools/setup_env.sh
	touch $@

demo: $(STAMP)
	$(VENV)/bin/glpose demo $(ARGS)

test: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/python -m pytest -q $(ARGS)

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .ruff_cache .hypothesis
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
