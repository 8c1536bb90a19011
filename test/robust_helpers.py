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
Helpers of the robustness tests: small bags, subprocess environments and output checks.

Kept apart from the tests so that the message, fault, file and shutdown suites build their
inputs the same way. Nothing here imports rclpy: the file tests run without ROS.
"""

from __future__ import annotations

import os
from pathlib import Path
import subprocess
from typing import Optional, Sequence

REPO_ROOT = Path(__file__).resolve().parent.parent
NS = 1_000_000_000
# Start of the synthetic bags' clock [ns]: a plausible epoch, far from 0, so that a bug which
# mixes wall-clock and bag time shows up as a huge age rather than passing by accident.
T0_NS = 1_700_000_000 * NS


def console_script(name: str) -> str:
    """Return installed executable ``name`` as ``ros2 run`` finds it (the test kit's lookup)."""
    from rubberfric_ros.testing.processes import installed_executable
    return installed_executable(name)


def child_env(domain_id: Optional[int] = None, **extra: str) -> dict:
    """
    Return the environment of a child process: the test kit's (localhost, our domain id).

    ``PYTHONPATH`` puts the work tree first, so the installed executables run the code under
    test rather than the copy ``make setup`` last installed.
    """
    from rubberfric_ros.testing.processes import child_environment
    if domain_id is None:
        domain_id = int(os.environ.get('ROS_DOMAIN_ID')
                        or os.environ.get('RUBBERFRIC_TEST_DOMAIN', '150'))
    env = child_environment(domain_id)
    env['PYTHONPATH'] = os.pathsep.join(
        [str(REPO_ROOT)] + [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p])
    env.setdefault('MPLBACKEND', 'Agg')
    env['PYTHONUNBUFFERED'] = '1'
    env.update(extra)
    return env


def run_script(name: str, args: Sequence[str], timeout: float = 60.0,
               env: Optional[dict] = None, cwd: Optional[Path] = None
               ) -> subprocess.CompletedProcess:
    """Run console script ``name`` with ``args``; return the completed process (text)."""
    return subprocess.run([console_script(name), *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env=env or child_env(), cwd=cwd,
                          stdin=subprocess.DEVNULL)


def assert_one_clear_line(returncode: int, stderr: str, *, words: Sequence[str] = ()) -> str:
    """
    Check the contract of a refused input: non-zero exit, one stderr line, no traceback.

    ``words`` (case-insensitive) must all appear in the line, so that the line says *why*.
    Returns the line.
    """
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert returncode != 0, f'exit 0 for a bad input; stderr={stderr!r}'
    assert 'Traceback' not in stderr, stderr
    assert len(lines) == 1, f'expected one stderr line, got {len(lines)}: {stderr!r}'
    for word in words:
        assert word.lower() in lines[0].lower(), f'{word!r} not in {lines[0]!r}'
    return lines[0]


def looks_complete(folder: Path) -> list[Path]:
    """
    Return the files under ``folder`` that look like finished outputs.

    A finished bag has ``metadata.yaml``; a finished figure is a ``.png``; a finished fit
    result a ``.json``/``.yaml``/``.csv``. Hidden staging files (``.name.partial``) do not count.
    """
    if not folder.exists():
        return []
    found = []
    for path in folder.rglob('*'):
        if any(part.startswith('.') for part in path.relative_to(folder).parts):
            continue
        if path.is_file() and path.suffix in ('.png', '.mcap', '.yaml', '.json', '.csv',
                                              '.pdf', '.svg'):
            found.append(path)
    return found


def wheel_bag(path: Path, count: int = 200, rate: float = 100.0,
              joint: str = 'wheel_fl') -> Path:
    """
    Write a small valid MCAP bag: ``count`` wheel-speed, velocity and steering messages.

    The streams are those of a car at 20 m/s (wheel speed 66.7 rad/s, no steering); the log time
    equals the header stamp. Returns the bag folder.
    """
    from rubberfric_ros.bag import messages
    from rubberfric_ros.bag.writer import write_bag

    topics = {'/wheel_speed': messages.JOINT_STATE, '/vehicle_velocity': messages.TWIST_STAMPED,
              '/steering': messages.JOINT_STATE}
    step = int(NS / rate)

    def generate():
        for i in range(count):
            stamp = T0_NS + i * step
            yield '/wheel_speed', stamp, messages.joint_state(
                stamp, [joint], velocity=[20.0 / 0.3 + 1e-3 * i])
            yield '/vehicle_velocity', stamp, messages.twist_stamped(
                stamp, (20.0, 0.0, 0.0), (0.0, 0.0, 0.0))
            yield '/steering', stamp, messages.joint_state(stamp, ['steer_fl'], position=[0.0])
    return write_bag(path, topics, generate(), {'rubberfric.scenario': 'robust-test'})


def mcap_file(bag: Path) -> Path:
    """Return the single ``.mcap`` file of bag folder ``bag``."""
    files = sorted(bag.glob('*.mcap'))
    assert len(files) == 1, files
    return files[0]


def rejected_counts(values: dict[str, str]) -> dict[str, int]:
    """Return the ``rejected.<reason>`` counters of a diagnostics key/value map."""
    return {k[len('rejected.'):]: int(v) for k, v in values.items()
            if k.startswith('rejected.')}
