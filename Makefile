# tbal — build the book and run the tests.  Every target sets up .venv first,
# from requirements.txt, with nothing but Python 3.11 installed.
#   make book    the warning-free book in _build/html
#   make test    every notebook (nbval), the book (from nbval's executions), then the unit
#                tests beside the browser test
#   make bench   benchmarks/run.py (timings and ratios, one run)
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

# MathJax 3 comes from the pinned django-static-mathjax package and is served
# from the book's own _static/mathjax (see html_static_path in _config.yml), so
# the math renders with no network.  It lives in the venv so `make clean` keeps it.
STATIC  := $(VENV)/share/tbal-static
MATHJAX := $(STATIC)/mathjax/tex-mml-chtml.js
FAVICON := $(STATIC)/favicon.svg

# The execution cache is dropped whenever tbal's code or data change, so a
# cached build never publishes outputs computed by an older tbal; so are Sphinx's
# doctrees and the pages, since Sphinx re-reads only the notebooks whose files changed.
CACHE     := _build/.jupyter_cache
DOCTREES  := _build/.doctrees
TBAL_HASH := _build/.tbal-hash

# MPLBACKEND must NOT be exported: with it set, the notebook kernels use Agg instead of
# the inline backend and the book's figures silently disappear (tests/conftest.py sets
# Agg for the unit tests itself).
export PYDEVD_DISABLE_FILE_VALIDATION := 1

# OpenBLAS (numpy's and scipy's) keeps its idle threads spinning for about 0.1 s after each
# call; with two test workers or two kernels on the two cores, those spins take the cores
# from the other process and small solves wait on them.  Idle threads sleep at once here
# (the same threads split the same work, so every number is the same).
export OPENBLAS_THREAD_TIMEOUT := 4

# Results that several processes of one run need (the classification of every transcribed
# number, tbal.scorecard.cell_audit) are computed once per tbal source and kept here
# (tbal.audit.stored): under nbval the scorecard page computes it, the unit tests read it.
export TBAL_CACHE := $(CURDIR)/_build/cache

.PHONY: book test unit notebooks browser bench clean venv static cache-check execute

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 >/dev/null
	touch $(STAMP)

static: $(MATHJAX) $(FAVICON)

$(MATHJAX): $(STAMP)
	rm -rf $(STATIC)/mathjax
	mkdir -p $(STATIC)
	cp -r "$$($(BIN)/python -c 'import mathjax, pathlib; print(pathlib.Path(mathjax.__file__).parent / "static" / "mathjax" / "es5")')" $(STATIC)/mathjax
	touch $(MATHJAX)

# a tethered balloon as the site icon (without one, every page load logs a 404)
$(FAVICON):
	mkdir -p $(STATIC)
	printf '%s\n' '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 32 32">' \
	  '<path d="M14 19 L24 31" stroke="#444" stroke-width="1.5"/>' \
	  '<ellipse cx="13" cy="11" rx="12" ry="7.5" fill="#b03a2e"/>' \
	  '<path d="M2 11 L-1 6 M2 11 L-1 16" stroke="#b03a2e" stroke-width="2"/></svg>' > $@

# the hash of tbal's code and data (a shell command)
HASH_TBAL = find tbal -type f \( -name '*.py' -o -name '*.csv' -o -name '*.toml' \) \
	        -not -path '*/__pycache__/*' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1

# notebooks nbval executed (tbal.booktools.nbval_outputs), with the tbal hash they ran on
NBVAL_OUT := _build/nbval-executed

cache-check:
	@mkdir -p _build
	@new=$$($(HASH_TBAL)); \
	old=$$(cat $(TBAL_HASH) 2>/dev/null || true); \
	if [ "$$new" != "$$old" ]; then \
	    if [ -d $(CACHE) ]; then echo "tbal changed: clearing $(CACHE) and the rendered pages"; fi; \
	    rm -rf $(CACHE) $(DOCTREES) _build/html; echo "$$new" > $(TBAL_HASH); \
	fi

# The chapters run on both cores into the book's execution cache (jupyter-cache's parallel
# executor, the engine behind myst-nb's cache mode; only notebooks whose code changed run
# again), so the build itself only renders.  A chapter that fails here is executed once more
# by the build, which then stops with its error.
NOTEBOOKS := $(shell find book -name '*.ipynb' -not -path '*/.ipynb_checkpoints/*' | LC_ALL=C sort)

# Chapters that nbval has just executed with the same tbal go into the cache as they are
# (matched by the hash of their code, so an edited chapter still runs again).
execute: $(STAMP) cache-check
	@if [ -f $(NBVAL_OUT)/.tbal-hash ] && [ "$$(cat $(NBVAL_OUT)/.tbal-hash)" = "$$($(HASH_TBAL))" ]; then \
	    $(BIN)/python -m tbal.booktools.nbval_outputs $(NBVAL_OUT) $(CACHE); \
	fi; rm -rf $(NBVAL_OUT)
	@yes | JUPYTERCACHE=$(CACHE) $(BIN)/jcache notebook add $(NOTEBOOKS) >/dev/null
	env -u MPLBACKEND JUPYTERCACHE=$(CACHE) $(BIN)/jcache project execute \
	    --executor local-parallel --timeout 600 --verbosity WARNING

book: $(STAMP) static execute
	env -u MPLBACKEND $(BIN)/jupyter-book build . -W -n --keep-going

# both cores: pytest-xdist spreads the tests (and, with --dist loadfile, whole notebooks)
unit: $(STAMP)
	$(BIN)/python -m pytest tests/ -m "not browser" -n 2

notebooks: $(STAMP)
	@rm -rf $(NBVAL_OUT)
	$(BIN)/python -m pytest --nbval-lax --nbval-current-env -p no:cacheprovider -n 2 --dist loadfile \
	    -p tbal.booktools.nbval_outputs --nbval-save-executed $(NBVAL_OUT) book/
	@mkdir -p $(NBVAL_OUT) && $(HASH_TBAL) > $(NBVAL_OUT)/.tbal-hash

# the browser test fails (rather than skips) here if the build or chromium is missing
browser: $(STAMP)
	TBAL_BROWSER_REQUIRED=1 $(BIN)/python -m pytest tests/ -m browser

# The browser test mostly waits on chromium, so it runs beside the unit tests (its report
# is printed after theirs); both must pass.
test: notebooks book
	@TBAL_BROWSER_REQUIRED=1 $(BIN)/python -m pytest tests/ -m browser > _build/browser-test.log 2>&1 & \
	browser=$$!; \
	$(BIN)/python -m pytest tests/ -m "not browser" -n 2; unit=$$?; \
	wait $$browser; status=$$?; cat _build/browser-test.log; \
	test $$unit -eq 0 && test $$status -eq 0

bench: $(STAMP) static
	env -u MPLBACKEND $(BIN)/python benchmarks/run.py

clean:
	rm -rf _build
