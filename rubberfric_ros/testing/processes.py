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
Child processes of a live test or the demo: the installed executables, started and ended by id.

ROS-free (rclpy is never imported here). Every child runs with localhost-only discovery, a domain
id of the caller's and its own log file; :meth:`Children.stop_all` ends each one by its process
id (SIGTERM, then SIGKILL after a timeout), so a failing test leaves nothing running.
"""

from __future__ import annotations

import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time
from typing import Optional

__all__ = ['Children', 'child_environment', 'installed_executable', 'queue_parameters',
           'wait_for_line', 'QUEUE_DEPTH']

# Queue depths that hold a whole bundled bag (3001 wheel-speed messages, 6 s at 500 Hz), so a
# slow machine makes a live run slower, never lossy.
QUEUE_DEPTH = 10000


def installed_executable(name: str) -> str:
    """
    Return ``<prefix>/lib/rubberfric_ros/<name>`` as ``ros2 run`` resolves it.

    Raises FileNotFoundError (one line, saying what to do) when the package or the executable
    is not installed.
    """
    from ament_index_python.packages import get_package_prefix, PackageNotFoundError
    try:
        prefix = Path(get_package_prefix('rubberfric_ros'))
    except (PackageNotFoundError, OSError, ValueError, KeyError) as exc:
        # A virtual environment with ROS from PyPI is its own prefix, AMENT_PREFIX_PATH or not.
        prefix = Path(sys.prefix)
        if not (prefix / 'lib' / 'rubberfric_ros' / name).exists():
            raise FileNotFoundError(f'rubberfric_ros is not installed ({exc}); run make '
                                    f'setup') from None
    path = prefix / 'lib' / 'rubberfric_ros' / name
    if not os.access(path, os.X_OK):
        raise FileNotFoundError(f'{path} is missing; run make setup')
    return str(path)


def child_environment(domain_id: int, log_dir: Optional[Path] = None) -> dict:
    """
    Return the environment of every child: localhost discovery, our domain, a log folder.

    ``log_dir`` None keeps the caller's ``ROS_LOG_DIR``.
    """
    env = dict(os.environ)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['ROS_DOMAIN_ID'] = str(domain_id)
    if log_dir is not None:
        env['ROS_LOG_DIR'] = str(log_dir)
    env.setdefault('AMENT_PREFIX_PATH', sys.prefix)
    env.setdefault('PYTHONUNBUFFERED', '1')
    return env


def queue_parameters(path: Path, node: str, inputs: list, outputs: list) -> Path:
    """Write a parameters file for ``node``: reliable inputs, queues deep enough for a bag."""
    import yaml
    overrides = {topic: {'subscription': {'depth': QUEUE_DEPTH}} for topic in inputs}
    overrides.update({topic: {'publisher': {'depth': QUEUE_DEPTH}} for topic in outputs})
    path.write_text(yaml.safe_dump({node: {'ros__parameters': {
        'input_qos': 'reliable', 'qos_overrides': overrides}}}), encoding='utf-8')
    return path


class Children:
    """The child processes; :meth:`stop_all` ends each one by its own id."""

    def __init__(self, env: dict, log_dir: Path) -> None:
        """Start nothing yet; children get ``env`` and log into ``log_dir``."""
        self.env = env
        self.log_dir = log_dir
        self.procs: dict = {}

    def start(self, name: str, argv: list, stdout=None) -> subprocess.Popen:
        """Start ``argv`` as child ``name`` (stderr, and stdout unless piped, into a log)."""
        log = open(self.log_dir / f'{name}.log', 'w', encoding='utf-8')
        proc = subprocess.Popen(argv, env=self.env, stdin=subprocess.DEVNULL,
                                stdout=stdout or log, stderr=log, text=True)
        self.procs[name] = (proc, log)
        return proc

    def stop(self, name: str, timeout: float = 5.0, signum: int = signal.SIGTERM) -> int:
        """Signal one child (SIGTERM), SIGKILL it after ``timeout`` [s]; return its exit code."""
        proc, log = self.procs.pop(name)
        if proc.poll() is None:
            proc.send_signal(signum)
            try:
                proc.wait(timeout)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(5.0)
        log.close()
        return proc.returncode

    def stop_all(self) -> None:
        """Stop every child still known, each by its process id."""
        for name in list(self.procs):
            self.stop(name)

    def log(self, name: str, lines: int = 5) -> str:
        """Return the last ``lines`` lines of a child's log."""
        path = self.log_dir / f'{name}.log'
        text = path.read_text(encoding='utf-8', errors='replace').strip().splitlines() \
            if path.exists() else []
        return '\n'.join(text[-lines:])


def wait_for_line(proc: subprocess.Popen, word: str, timeout: float) -> bool:
    """Return whether ``proc`` printed the line ``word`` on its piped stdout within ``timeout``."""
    ready = threading.Event()

    def watch():
        for line in proc.stdout:
            if line.strip() == word:
                ready.set()
    threading.Thread(target=watch, daemon=True).start()
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if ready.wait(0.1):
            return True
    return ready.is_set()
