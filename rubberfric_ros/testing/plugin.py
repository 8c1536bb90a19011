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
The pytest plugin of rubberfric_ros (entry point ``pytest11``: loaded by every pytest run).

Fixtures for smart-tire integration tests, all function-scoped factories whose processes end
with the test, passed or failed:

- ``rubberfric_domain``: the ROS domain id of the session (``--rubberfric-domain N``, else
  ``RUBBERFRIC_TEST_DOMAIN``, else one derived from the process id in 1-59); every process
  gets it and localhost-only discovery;
- ``rubberfric_estimator(params=None, parameters=None, sim_time=False, node=None)``: the
  installed estimator, one or several tires as the parameters say (``node='/fl/estimator'``:
  one node of a file with a node per tire), driven through its lifecycle to active; returns a
  :class:`~rubberfric_ros.testing.live.LiveEstimator`;
- ``rubberfric_recorder(estimator, topics=None)``: records the estimator's outputs (or
  ``topics``: name -> type) into a bag; ``.stop()`` closes it and returns its folder;
- ``rubberfric_replay(bag, estimator, rate=1.0, topics=None, clock=False)``: publishes the
  bag's inputs of the estimator with their timing (``clock``: and ``/clock``, for an
  estimator started with ``sim_time=True``), then waits until the estimator has answered
  every wheel-speed message of the bag.

:func:`rubberfric_ros.testing.score` then scores the recorded outputs against the bag's ground
truth with the figures and the gate of ``rubberfric evaluate``. Nothing here imports rclpy when
the plugin loads: only a test that starts an estimator does (pytest runs where ROS is absent).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

__all__ = ['pytest_addoption', 'pytest_configure']

_ENV = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST'}


def pytest_addoption(parser) -> None:
    """Add ``--rubberfric-domain``."""
    group = parser.getgroup('rubberfric', 'rubberfric_ros integration tests')
    group.addoption('--rubberfric-domain', type=int, default=None, metavar='N',
                    help='ROS_DOMAIN_ID of the live estimators (default: '
                         'RUBBERFRIC_TEST_DOMAIN, else 1 + pid % 59)')


def pytest_configure(config) -> None:
    """Register the ``rubberfric_live`` marker of tests that start live processes."""
    config.addinivalue_line('markers', 'rubberfric_live: starts a live estimator (needs ROS)')


@pytest.fixture(scope='session')
def rubberfric_domain(request) -> int:
    """Return this session's domain id; discovery stays on this machine (LOCALHOST)."""
    chosen = request.config.getoption('--rubberfric-domain')
    if chosen is None:
        chosen = int(os.environ.get('RUBBERFRIC_TEST_DOMAIN', 1 + os.getpid() % 59))
    if not 0 <= chosen <= 101:
        raise pytest.UsageError(f'--rubberfric-domain must be in 0..101, got {chosen}')
    # The client of the lifecycle services lives in this process: its discovery too.
    saved = {k: os.environ.get(k) for k in _ENV}
    os.environ.update(_ENV)
    yield chosen
    for key, value in saved.items():
        if value is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = value


@pytest.fixture
def rubberfric_processes(rubberfric_domain, tmp_path):
    """Yield the test's child processes (logs in ``tmp_path/logs``); all stop at teardown."""
    from rubberfric_ros.testing.processes import child_environment, Children
    logs = tmp_path / 'logs'
    logs.mkdir(exist_ok=True)
    children = Children(child_environment(rubberfric_domain, logs), logs)
    yield children
    children.stop_all()


@pytest.fixture
def rubberfric_estimator(rubberfric_domain, rubberfric_processes, tmp_path):
    """Return a function that starts an estimator (see the module docstring)."""
    from rubberfric_ros.testing.live import start_estimator
    started = []

    def start(params=None, parameters=None, sim_time=False, timeout=60.0, node=None):
        name = 'estimator' if not started else f'estimator{len(started)}'
        live = start_estimator(rubberfric_processes, tmp_path, rubberfric_domain,
                               Path(params) if params is not None else None, parameters,
                               sim_time, timeout, name, node)
        started.append(live)
        return live
    yield start
    for live in started:
        if live.lifecycle is not None:
            live.lifecycle.close()


@pytest.fixture
def rubberfric_recorder(rubberfric_processes, tmp_path):
    """Return a function that records an estimator's outputs (or ``topics``) into a bag."""
    from rubberfric_ros.testing.live import start_recorder
    count = [0]

    def record(estimator=None, topics=None):
        if topics is None:
            if estimator is None:
                raise ValueError('give the estimator whose outputs to record, or topics')
            topics = estimator.outputs
        count[0] += 1
        path = tmp_path / f'outputs_{count[0]}'
        return start_recorder(rubberfric_processes, path, dict(topics), name=f'record{count[0]}',
                              estimator=estimator)
    return record


@pytest.fixture
def rubberfric_replay(rubberfric_processes):
    """Return a function that replays a bag's inputs into an estimator, until it answered."""
    from rubberfric_ros.bag.reader import bag_info
    from rubberfric_ros.testing.live import replay

    def play(bag, estimator=None, rate=1.0, topics=None, clock=False, timeout=600.0):
        if topics is None and estimator is None:
            raise ValueError('give the estimator to replay into, or topics')
        info = bag_info(bag)
        if topics is None:
            topics = [t for t in estimator.inputs if t in info.topics]
        before = min(estimator.answered().values(), default=0) if estimator else 0
        replay(rubberfric_processes, Path(bag), list(topics), rate, clock, timeout,
               meanwhile=estimator.take if estimator is not None else None)
        if estimator is not None and '/wheel_speed' in topics:
            # Done when every wheel-speed message has its answer, not after some idle time.
            estimator.wait_answered(before + info.counts['/wheel_speed'], timeout)
    return play
