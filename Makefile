# The two commands of the README: `make demo` (the main job) and `make test`.
# Each builds what is missing from nothing: a virtual environment with every dependency pinned
# (requirements.txt + constraints.txt), the rubberfric_msgs interface package built into it, and
# this package installed into it so that the ament index and `lib/rubberfric_ros/<exe>` resolve
# as `ros2 run` expects. Stamps make a second run start its real work within seconds.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
PYTHON ?= python3
VENV := .venv
VENV_ABS := $(abspath $(VENV))
PY := $(VENV)/bin/python
PIP := $(PY) -m pip --disable-pip-version-check -q

# Localhost-only DDS discovery, always (default discovery multicasts off the machine).
export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST
export ROS_DOMAIN_ID ?= 57
export AMENT_PREFIX_PATH := $(VENV_ABS)
export CMAKE_PREFIX_PATH := $(VENV_ABS)
export ROS_LOG_DIR ?= $(abspath build/ros_log)
export MPLBACKEND := Agg
# One BLAS thread per process: the test workers and the node's small matrices lose to OpenBLAS's
# threads waiting on each other on a loaded 2-core machine (ten times the CPU; test/conftest.py).
export OPENBLAS_NUM_THREADS ?= 1
# Bytecode (and pytest's rewritten test modules) cached under build/, not beside the sources:
# the tree stays clean, and the test workers and the processes they start (which import the
# work tree) stop recompiling the package every time. Setup compiles the environment and the
# work tree into that cache once, and collects the tests (pytest's rewritten modules): the first
# run's three workers and every process they start would otherwise compile them for themselves.
export PYTHONPYCACHEPREFIX := $(abspath build/pycache)
# An environment that sets PYTHONDONTWRITEBYTECODE (this one does) would keep that cache empty:
# every test worker and every process it starts would compile the work tree's package, and
# pytest would rewrite every test module, on every run.
unexport PYTHONDONTWRITEBYTECODE

# The ros-jazzy-* wheels pinned here are the cp311 builds, and their CMake files name Python 3.11:
# another Python fails late and obscurely, so say so in one line first.
REQUIRED_PYTHON := 3.11
define check_python
v=$$($(1) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null || echo none); \
test "$$v" = $(REQUIRED_PYTHON) || { echo "setup: error: $(1) is Python $$v, the ros-jazzy-* wheels \
need Python $(REQUIRED_PYTHON) (run: make PYTHON=python$(REQUIRED_PYTHON) setup)" >&2; exit 1; }
endef

DEPS_STAMP := $(VENV)/.stamp-deps
MSGS_STAMP := $(VENV)/.stamp-msgs
PKG_STAMP := $(VENV)/.stamp-pkg
MSG_SOURCES := $(wildcard msg_defs/rubberfric_msgs/msg/*.msg) \
	msg_defs/rubberfric_msgs/CMakeLists.txt msg_defs/rubberfric_msgs/package.xml
PKG_SOURCES := setup.py setup.cfg package.xml resource/rubberfric_ros \
	$(shell find rubberfric_ros config launch -type f -not -name '*.pyc' 2>/dev/null)
EXECUTABLES := estimator replay record rubberfric
OUT ?= out

.PHONY: all setup test fuzz demo bench lint figures clean distclean

all: setup
setup: $(PKG_STAMP)

$(DEPS_STAMP): requirements.txt constraints.txt tools/fix_ros_cmake_paths.py
	@echo '== setup: virtual environment with pinned dependencies (about a minute, once)'
	@$(call check_python,$(if $(wildcard $(PY)),$(PY),$(PYTHON)))
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install pip==26.3
	$(PIP) install -r requirements.txt -c constraints.txt
	$(PY) tools/fix_ros_cmake_paths.py $(VENV)
	touch $@

$(MSGS_STAMP): $(DEPS_STAMP) $(MSG_SOURCES)
	@echo '== setup: building the rubberfric_msgs interface package into $(VENV)'
	rm -rf build/rubberfric_msgs && mkdir -p build
	cmake -S msg_defs/rubberfric_msgs -B build/rubberfric_msgs -DCMAKE_INSTALL_PREFIX=$(VENV_ABS) \
		-DPython3_EXECUTABLE=$(VENV_ABS)/bin/python -DBUILD_TESTING=OFF > build/msgs-configure.log 2>&1 \
		|| { cat build/msgs-configure.log; exit 1; }
	cmake --build build/rubberfric_msgs -j 2 > build/msgs-build.log 2>&1 \
		|| { tail -50 build/msgs-build.log; exit 1; }
	cmake --install build/rubberfric_msgs > /dev/null
	$(PY) -c 'import rubberfric_msgs.msg as m; m.TreadDeformation(); m.FrictionEstimate()'
	touch $@

$(PKG_STAMP): $(MSGS_STAMP) $(PKG_SOURCES)
	@echo '== setup: installing rubberfric_ros into $(VENV)'
	rm -rf build/lib build/bdist.* rubberfric_ros.egg-info
	$(PIP) install --no-deps --no-build-isolation .
	mkdir -p $(VENV)/lib/rubberfric_ros
	for exe in $(EXECUTABLES); do ln -sf ../../bin/$$exe $(VENV)/lib/rubberfric_ros/$$exe; done
	@echo '== setup: compiling the environment to bytecode in build/pycache'
	$(PY) -m compileall -q -j 2 $(VENV_ABS)/lib/python$(REQUIRED_PYTHON)/site-packages \
		$(abspath rubberfric_ros) > /dev/null
	@# pytest rewrites the test modules' asserts into bytecode of its own (into the same cache):
	@# once here, not once per test worker in the first run.
	@mkdir -p $(ROS_LOG_DIR)
	$(PY) -m pytest --collect-only -q -p no:cacheprovider test > /dev/null
	touch $@

# Three workers (pytest-xdist) on two cores, a file to a worker: most tests wait on DDS or on
# child processes, and a file's module fixtures are then built once. TEST_WORKERS=0: one process.
TEST_WORKERS ?= 3
test: $(PKG_STAMP)
	@mkdir -p $(ROS_LOG_DIR)
	$(PY) -m pytest test $(if $(filter-out 0,$(TEST_WORKERS)),-n $(TEST_WORKERS) --dist loadfile)

# The adversarial-message tests at the volume they were first run at (10 000 episodes per input).
fuzz: $(PKG_STAMP)
	@mkdir -p $(ROS_LOG_DIR)
	RUBBERFRIC_FUZZ_EXAMPLES=10000 $(PY) -m pytest test/test_robust_messages.py

demo: $(PKG_STAMP)
	@mkdir -p $(ROS_LOG_DIR) $(OUT)
	$(PY) -m rubberfric_ros.demo --out $(OUT)

bench: $(PKG_STAMP)
	@mkdir -p $(ROS_LOG_DIR)
	for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b; done

figures: $(PKG_STAMP)
	$(VENV)/bin/rubberfric figures $(OUT)/figures

clean:
	rm -rf build rubberfric_ros.egg-info $(OUT) .pytest_cache

distclean: clean
	rm -rf $(VENV)
