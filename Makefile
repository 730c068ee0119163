# spacerobot-fmu: build, package and test the FMUs. `make demo` and `make test` set up a fresh
# machine by themselves (Debian packages, the Python venv); `.ci/run` is `make test`.

SHELL := /bin/bash
.DEFAULT_GOAL := test

PYTHON ?= python3
VENV := .venv
VENV_STAMP := $(VENV)/.requirements-installed
PACKAGE_STAMP := $(VENV)/.package-installed
TARGET_DIR := $(or $(CARGO_TARGET_DIR),target)
# libclang-dev: bindgen in fmi-sys (the rust-fmi importer the Rust tests use); binutils: nm;
# chromium: the animation pages' browser (their tests, the README's pictures). Node.js and npm
# (the viewer's build) come with the machine.
DEB_PACKAGES := libclang-dev binutils chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup deb-packages viewer fmus wheel model-descriptions test rust-test python-test demo \
  animation-pictures study lint bench mutants clean distclean

setup: deb-packages $(PACKAGE_STAMP) viewer

# Installs only what is missing; apt-get runs non-interactively and only when needed.
deb-packages:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg -s "$$p" >/dev/null 2>&1 || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(VENV_STAMP): requirements.txt
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --disable-pip-version-check --no-input -q -r requirements.txt
	touch $@

# The Python package (python/src/spacerobot_fmu), editable: source edits need no reinstall,
# a changed pyproject.toml (or a new venv) does.
$(PACKAGE_STAMP): $(VENV_STAMP) python/pyproject.toml
	$(VENV)/bin/pip install --disable-pip-version-check --no-input -q -e python/
	touch $@

# The animation pages' viewer (web/: three.js and the page's kinematics), bundled into the one
# script that spacerobot_fmu.animate inlines into every page; the versions are pinned by
# web/package-lock.json.
VIEWER := web/dist/viewer.js
viewer: $(VIEWER)

$(VIEWER): web/package-lock.json web/package.json $(wildcard web/src/*.js)
	cd web && npm ci --no-audit --no-fund && npm run build

# The exporter and the one cdylib that serves every FMU.
EXPORTER := $(TARGET_DIR)/release/spacerobot-fmu
# The robots shipped in robots/ whose model descriptions are committed as golden files.
GOLDEN_ROBOTS := robots/paper.toml robots/example3d.toml

# dist/ (FMI 2.0) and dist/fmi3/ (FMI 3.0) get the FMUs of the shipped robots (the paper's
# SpaceRobot and PolynomialPlanner, the 3D example's Servicer) and the layer's test model,
# each for Co-Simulation and Model Exchange; they are emptied first so that they hold
# exactly those.
fmus:
	cargo build --release --lib --bin spacerobot-fmu
	rm -f dist/*.fmu dist/fmi3/*.fmu
	$(EXPORTER) export robots/paper.toml --out dist
	$(EXPORTER) export robots/example3d.toml --out dist
	$(EXPORTER) oscillator --out dist

# The wheel for Python users (maturin, python/pyproject.toml's [tool.maturin]):
# WHEEL_DIR/spacerobot_fmu-<version>-py3-none-manylinux_2_35_x86_64.whl, the Python package with
# the `spacerobot-fmu` command and the FMU library it packs (staged in python/build/wheel-data/
# as the wheel's <prefix>/lib/spacerobot_fmu/). Reuses the cargo build of `make fmus`.
WHEEL_DIR ?= dist/wheels
WHEEL_LIBRARY_DIR := python/build/wheel-data/data/lib/spacerobot_fmu
wheel: $(PACKAGE_STAMP)
	cargo build --release --lib --bin spacerobot-fmu
	rm -rf python/build/wheel-data
	mkdir -p $(WHEEL_LIBRARY_DIR)
	cp $(TARGET_DIR)/release/libspacerobot_fmu.so $(WHEEL_LIBRARY_DIR)/
	cd python && $(CURDIR)/$(VENV)/bin/maturin build --release --target-dir $(abspath $(TARGET_DIR)) \
	  --out $(abspath $(WHEEL_DIR))

# Rewrites the committed golden files modelDescription/<modelIdentifier>.xml (FMI 2.0) and
# modelDescription/fmi3/<modelIdentifier>.xml (FMI 3.0).
model-descriptions:
	cargo build --release --bin spacerobot-fmu
	$(EXPORTER) model-descriptions --out modelDescription $(GOLDEN_ROBOTS)

test: setup rust-test fmus python-test

rust-test:
	cargo test --release

python-test: setup
	$(VENV)/bin/pytest -q tests/python

demo: setup fmus
	$(VENV)/bin/python -m spacerobot_fmu.paper.demo

# The README's pictures of the animation pages mid-motion: examples/animation_*.png.
animation-pictures: setup fmus
	$(VENV)/bin/python examples/animation_pictures.py --pictures examples

# A small default study of each kind on a LocalCluster (one worker per core), for the paper's
# robot and the 3D Servicer (its attitude map for a 5 s motion, where T_min splits the map):
# dist/studies/. The same command takes --scheduler ADDRESS (or SPACEROBOT_DASK_SCHEDULER) for
# a cluster.
STUDY_SAMPLES ?= 200
SERVICER_STUDY_SAMPLES ?= 32
study: setup fmus
	$(VENV)/bin/python -m spacerobot_fmu.studies uncertainty --samples $(STUDY_SAMPLES) --overwrite \
	  --out dist/studies/uncertainty
	$(VENV)/bin/python -m spacerobot_fmu.studies reachability --overwrite --out dist/studies/reachability
	$(VENV)/bin/python -m spacerobot_fmu.studies uncertainty --robot Servicer --samples $(SERVICER_STUDY_SAMPLES) \
	  --overwrite --out dist/studies/servicer_uncertainty
	$(VENV)/bin/python -m spacerobot_fmu.studies reachability --robot Servicer --planner-param T=5 --overwrite \
	  --out dist/studies/servicer_reachability

lint:
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings

bench:
	cargo bench

# Mutation testing of the physics, motor, servo and planner math (not part of `make test`):
# scope, test filter and profile in .cargo/mutants.toml, results in mutants.out/, the last
# result in README.md. Needs `cargo install cargo-mutants --locked`. The dependencies are
# built once into target/mutants-target and kept; MUTANTS_ARGS narrows a run, e.g.
# `make mutants MUTANTS_ARGS="-F ^src/planner/math.rs"`, or `--iterate` to retry only the
# mutants the last run missed.
MUTANTS_ARGS ?=
mutants:
	CARGO_TARGET_DIR=$(CURDIR)/target/mutants-target cargo mutants -j 1 $(MUTANTS_ARGS)

clean:
	cargo clean
	rm -rf dist python/build .pytest_cache tests/python/__pycache__ web/dist

distclean: clean
	rm -rf $(VENV) web/node_modules
