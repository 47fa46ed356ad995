# The kit's two commands are `make demo` and `make test`; both set up .venv first.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
PY := $(VENV)/bin/python
# The stamp's name carries a hash of pyproject.toml, so a changed dependency list reinstalls.
STAMP := $(VENV)/.installed-$(shell sha1sum pyproject.toml | cut -c1-12)
export MPLBACKEND := Agg
export PYVISTA_OFF_SCREEN := true
export VTK_DEFAULT_OPENGL_WINDOW := vtkEGLRenderWindow

.PHONY: setup demo test lectures bench release clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[test]'
	rm -f $(VENV)/.installed-*
	touch $@

demo: $(STAMP)
	$(PY) -m autograder demo

test: $(STAMP)
	$(PY) -m pytest

lectures: $(STAMP)
	$(PY) lectures/build.py --out build/lectures

bench: $(STAMP)
	$(PY) -m autograder bench

release: $(STAMP)
	$(PY) -m autograder release --out build/student-bundle

clean:
	rm -rf build .pytest_cache
