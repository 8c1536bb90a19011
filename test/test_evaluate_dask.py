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
``rubberfric evaluate --engine dask``: the same bytes as the local engine, localhost only.

A LocalCluster of two worker processes on 127.0.0.1 evaluates bundled bags and a corrupt one;
the Parquet files must equal the local engine's byte for byte, the bad bag must fail the same
way, and while the cluster runs no socket of this process tree may listen anywhere but
127.0.0.1.
"""

import json
from pathlib import Path
import shutil
import subprocess
import sys

from conftest import REPO_ROOT
import psutil
import pytest
from rubberfric_ros.analysis import batch

BAGS = REPO_ROOT / 'bags'
# Two good bags, one per worker, and a corrupt one.
NAMES = ('braking', 'cornering')


def _cli(*args):
    return subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', 'evaluate', *args],
                          cwd=REPO_ROOT, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope='module')
def bags(tmp_path_factory):
    """Return the bag arguments: two bundled bags and a truncated copy of one."""
    root = tmp_path_factory.mktemp('bags')
    corrupt = root / 'corrupt'
    shutil.copytree(BAGS / 'braking', corrupt)
    mcap = corrupt / 'braking.mcap'
    mcap.write_bytes(mcap.read_bytes()[:200_000])
    return [str(BAGS / n) for n in NAMES] + [str(corrupt)]


def _sockets(process: psutil.Process) -> tuple[list, list]:
    """Return the TCP addresses listened on and connected to by a process and its children."""
    listening, peers = [], []
    for p in [process, *process.children(recursive=True)]:
        try:
            for c in p.net_connections(kind='tcp'):
                if c.status == psutil.CONN_LISTEN:
                    listening.append(c.laddr)
                elif c.raddr:
                    peers.append(c.raddr)
        except psutil.NoSuchProcess:
            pass
    return listening, peers


def _evaluate(capfd, *args) -> tuple[int, str, str]:
    """Run ``rubberfric evaluate`` in this process; return (exit code, stdout, stderr)."""
    from rubberfric_ros.cli import main
    capfd.readouterr()
    code = main(['evaluate', *args])
    out, err = capfd.readouterr()
    return code, out, err


def test_dask_writes_the_same_bytes_as_the_local_engine_on_127_0_0_1_only(
        bags, tmp_path, capfd, monkeypatch):
    """
    The command on both engines; the cluster's sockets looked at as each result arrives.

    The cluster is up while its outcomes arrive: the scheduler, the nannies and the workers
    listen then, so the sockets of this process and its children are read at each one.
    """
    seen = []
    original = batch.run_dask

    def watched(*args, **kwargs):
        for outcome in original(*args, **kwargs):
            seen.append(_sockets(psutil.Process()))
            yield outcome
    monkeypatch.setattr(batch, 'run_dask', watched)
    local = _evaluate(capfd, *bags, '--out', str(tmp_path / 'local'), '--json')
    assert not seen
    dask = _evaluate(capfd, *bags, '--out', str(tmp_path / 'dask'), '--json', '--engine',
                     'dask', '--workers', '2')
    for code, _, err in (local, dask):
        assert code == 1, err
        assert 'Traceback' not in err
        bad = [line for line in err.splitlines() if 'corrupt' in line]
        assert len(bad) == 1, err
    assert sorted(local[2].splitlines()) == sorted(dask[2].splitlines())

    def written(folder):
        return sorted(str(p.relative_to(folder)) for p in folder.rglob('*') if p.is_file())
    files = written(tmp_path / 'local')
    assert files == sorted(f'{d}/{n}.parquet' for n in NAMES
                           for d in ('cycles', 'tread', 'summary'))
    assert written(tmp_path / 'dask') == files
    for name in files:
        assert (tmp_path / 'local' / name).read_bytes() == \
            (tmp_path / 'dask' / name).read_bytes(), name
    a, b = json.loads(local[1]), json.loads(dask[1])
    assert a['engine'] == 'local' and b['engine'] == 'dask'

    def errors(report):
        return {r['name']: r['errors'] for r in report['bags']}
    assert errors(a) == errors(b)
    # Three outcomes (two bags and the corrupt one); the scheduler, two nannies and two
    # workers at least, listening on 127.0.0.1 and talking to it only.
    assert len(seen) == 3
    listening = [a for s in seen for a in s[0]]
    peers = [a for s in seen for a in s[1]]
    assert len({a.port for a in listening}) >= 5, listening
    assert {a.ip for a in listening} == {'127.0.0.1'}, listening
    assert peers and {a.ip for a in peers} == {'127.0.0.1'}, peers


def test_a_cluster_without_workers_fails_its_bags(bags, tmp_path, monkeypatch):
    """
    A local cluster whose workers are all gone fails each bag with the reason, not a hang.

    Workers that die or never start (seen: a broken install they could not import) left the
    tasks waiting forever; after the grace period each bag fails.
    """
    original = batch.local_cluster
    monkeypatch.setattr(batch, 'local_cluster', lambda workers: original(0))
    monkeypatch.setattr(batch, 'NO_WORKER_GRACE', 1.0)
    outcomes = list(batch.run_dask(batch.plan(bags[:2]), Path(tmp_path), workers=2))
    assert len(outcomes) == 2
    for outcome in outcomes:
        assert 'no Dask worker alive for 1 s' in outcome.error, outcome.error
        assert outcome.error.startswith(outcome.job.bag)
    assert not any(Path(tmp_path).iterdir())


def test_an_unreachable_scheduler_is_one_line_and_exit_2(tmp_path):
    # Port 9 (discard) has no listener here: the client gives up after its 10 s timeout.
    result = _cli(str(BAGS / 'braking'), '--out', str(tmp_path), '--engine', 'dask',
                  '--scheduler', 'tcp://127.0.0.1:9')
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and 'cannot reach the Dask scheduler tcp://127.0.0.1:9' in lines[0]
    assert not (tmp_path / 'cycles').exists()
