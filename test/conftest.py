# Copyright 2026 The rubberfric_ros authors
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""
Test-wide environment: localhost-only DDS discovery, a private domain id, a temp log folder.

This runs before any test module imports rclpy. Default DDS discovery multicasts off the machine,
which these tests must never do, so the range is forced to LOCALHOST here and in the Makefile.
"""

import os
from pathlib import Path
import sys
import tempfile

import pytest

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
# A domain id of our own, derived from the process id, so parallel runs do not hear each other;
# within 1-59, the part of ROS 2's safe range (0-101 on Linux) that the demo (60-99) and the
# benchmarks (61, 83) do not use. Above 101 the DDS ports run into the ephemeral port range.
os.environ.setdefault('RUBBERFRIC_TEST_DOMAIN', str(1 + os.getpid() % 59))
# pytest-xdist workers inherit the controller's environment, hence its domain: each worker moves
# to the next one, so the ROS tests of two workers never hear each other.
_WORKER = os.environ.get('PYTEST_XDIST_WORKER', '')
if _WORKER.startswith('gw') and 'RUBBERFRIC_TEST_DOMAIN_BASE' not in os.environ:
    os.environ['RUBBERFRIC_TEST_DOMAIN_BASE'] = os.environ['RUBBERFRIC_TEST_DOMAIN']
    os.environ['RUBBERFRIC_TEST_DOMAIN'] = str(
        1 + (int(os.environ['RUBBERFRIC_TEST_DOMAIN_BASE']) - 1 + int(_WORKER[2:])) % 59)
os.environ['ROS_DOMAIN_ID'] = os.environ['RUBBERFRIC_TEST_DOMAIN']
os.environ.setdefault('ROS_LOG_DIR', tempfile.mkdtemp(prefix='rubberfric-roslog-'))
os.environ.setdefault('AMENT_PREFIX_PATH', sys.prefix)
os.environ.setdefault('MPLBACKEND', 'Agg')
# One BLAS thread per process (and the processes the tests start inherit it): the suite runs
# three workers on two cores, and OpenBLAS's threads for a 100 x 100 product of the tread
# inversion then wait on each other, ten times the CPU of one thread (docs/performance.md).
# Numpy reads it when first imported, which is after this file.
os.environ.setdefault('OPENBLAS_NUM_THREADS', '1')

REPO_ROOT = Path(__file__).resolve().parent.parent


def flat_parameters(tree: dict, prefix: str = '') -> dict:
    """Return a parameters tree as ROS names: ``{'a': {'b': 1}}`` -> ``{'a.b': 1}``."""
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flat_parameters(value, f'{prefix}{key}.'))
        else:
            out[prefix + key] = value
    return out


def _shared_folder(tmp_path_factory) -> Path:
    """Return a folder all xdist workers of this run share (the run's own base temp)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if _WORKER.startswith('gw') else base


@pytest.fixture(scope='session')
def bundled_offline(tmp_path_factory):
    """
    Return ``get(name, params='')``: the offline run of bundled bag ``name``.

    What ``evaluate_to_bytes`` returns (Parquet bytes of cycles and passes, the run), computed
    once per test run, whichever xdist worker asks first (a file lock makes the others wait):
    several test files judge the same eight runs, and each bag costs seconds. Every call
    returns a fresh copy, so a test that changes it cannot change another's.
    """
    import fcntl
    import pickle

    from rubberfric_ros.analysis.offline import evaluate_to_bytes
    from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup
    folder = _shared_folder(tmp_path_factory) / 'bundled-offline'
    folder.mkdir(exist_ok=True)

    def get(name: str, params: str = '') -> dict:
        """``params``: a parameters file of the bag by name (default: the bag's default)."""
        key = f'{name}-{params or "default"}'
        path = folder / f'{key}.pickle'
        with open(folder / f'{key}.lock', 'w') as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not path.exists():
                bag = REPO_ROOT / 'bags' / name
                setup = vehicle_setup(bag / params if params else default_parameter_file(bag))
                result = evaluate_to_bytes(str(bag), setup)
                staged = path.with_suffix('.partial')
                staged.write_bytes(pickle.dumps(result))
                staged.replace(path)
            data = path.read_bytes()
        return pickle.loads(data)
    return get
