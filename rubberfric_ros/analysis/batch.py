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
Many bags through offline re-estimation: on this process, or one task per bag on Dask.

ROS-free. :func:`plan` turns command-line arguments into jobs (a folder of bags expands to the
bags below it; each bag gets its output name and its parameters file), :func:`run_local` and
:func:`run_dask` evaluate them and write ``<out>/cycles/<name>.parquet`` (one row per tire and
cycle), ``<out>/tread/<name>.parquet`` (one row per tire and tread pass) and
``<out>/summary/<name>.parquet`` (one row per tire: the figures of :mod:`.health`), so that each
folder
reads as one table of every bag (``pandas.read_parquet('<out>/cycles')``). Both engines
produce the files through
:func:`rubberfric_ros.analysis.offline.evaluate_to_bytes`, so their bytes are identical. A bag
that fails is reported with one line and the others still run.

The Dask engine starts a ``LocalCluster`` on 127.0.0.1 only (no dashboard) unless given the
address of a running scheduler; its workers must be able to read the bag paths (a shared file
system) and import this package at the same version. Results travel back to this process,
which writes every file.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
import os
from pathlib import Path
from typing import Callable, Iterable, Iterator, Optional

from rubberfric_ros.analysis.health import bag_figures, summary_bytes
from rubberfric_ros.analysis.offline import BagRun, evaluate_to_bytes
from rubberfric_ros.analysis.paramfile import (default_parameter_file, PARAMETER_FILES,
                                               ParameterFileError, vehicle_setup, VehicleSetup)
from rubberfric_ros.support.files import atomic_path

__all__ = ['Job', 'Outcome', 'plan', 'find_bags', 'run_local', 'run_dask', 'output_paths']

CYCLES_FOLDER = 'cycles'
PASSES_FOLDER = 'tread'
SUMMARY_FOLDER = 'summary'


@dataclass(frozen=True)
class Job:
    """One bag to evaluate: its path, output name and setup (or why it cannot run)."""

    bag: str
    name: str
    setup: Optional[VehicleSetup]
    error: str = ''


@dataclass(frozen=True)
class Outcome:
    """
    What became of a job: the run, the files written and ``figures`` per tire, or the error.

    ``figures`` maps each tire to its :class:`~rubberfric_ros.analysis.health.TireFigures`.
    """

    job: Job
    run: Optional[BagRun] = None
    files: tuple = ()
    error: str = ''
    figures: Optional[dict] = None


def _is_bag(path: Path) -> bool:
    return path.is_file() or (path / 'metadata.yaml').is_file() or any(path.glob('*.mcap'))


def find_bags(argument: str) -> list[Path]:
    """Return the bag at ``argument``, or the bags below a folder that is no bag itself."""
    path = Path(argument)
    if not path.exists() or _is_bag(path):
        return [path]
    found = sorted({p.parent for p in path.rglob('metadata.yaml')})
    return found


def _names(bags: list[Path]) -> list[str]:
    names = [b.name if b.is_dir() or not b.suffix else b.stem for b in bags]
    if len(set(names)) == len(names):
        return names
    # The same folder name twice (vehicle1/drive_01, vehicle2/drive_01): name each by its
    # path below the folder all of them share.
    resolved = [b.resolve() for b in bags]
    common = Path(os.path.commonpath([str(p) for p in resolved]))
    names = []
    for path, original in zip(resolved, bags):
        relative = path.relative_to(common) if path != common else Path(path.name)
        parts = list(relative.parts)
        if original.is_file() and original.suffix:
            parts[-1] = original.stem
        names.append('__'.join(parts) or path.name)
    counts = Counter(names)
    return [n if counts[n] == 1 else f'{n}_{k}' for k, n in enumerate(names)]


def plan(arguments: Iterable[str], params: Optional[str] = None) -> list[Job]:
    """
    Return one job per bag named by ``arguments`` (bags or folders of bags).

    With ``params`` every bag uses that file (a ParameterFileError is raised at once: it is
    the user's mistake for the whole batch); without, each bag uses the ``vehicle.yaml`` or
    ``params.yaml`` inside its folder, and a bag without one becomes a failed job.
    """
    bags: list[Path] = []
    empty: list[str] = []
    for argument in arguments:
        found = find_bags(argument)
        if not found:
            empty.append(argument)
        bags.extend(found)
    shared = vehicle_setup(params) if params else None
    jobs = [Job(a, a, None, f'{a}: a folder with no bags in it (no metadata.yaml below it)')
            for a in empty]
    cache: dict = {}
    for bag, name in zip(bags, _names(bags)):
        label = str(bag)
        if not bag.exists():
            jobs.append(Job(label, name, None, f'{label}: no such bag'))
            continue
        if shared is not None:
            jobs.append(Job(label, name, shared))
            continue
        found = default_parameter_file(bag)
        if found is None:
            jobs.append(Job(label, name, None,
                            f'{label}: no {" or ".join(PARAMETER_FILES)} beside the bag; give '
                            f'--params FILE'))
            continue
        try:
            if found not in cache:
                cache[found] = vehicle_setup(found)
            jobs.append(Job(label, name, cache[found]))
        except ParameterFileError as error:
            jobs.append(Job(label, name, None, f'{label}: {error}'))
    return jobs


def output_paths(out: Path, name: str) -> tuple[Path, Path]:
    """Return the cycle and tread-pass Parquet paths of output ``name`` in ``out``."""
    return out / CYCLES_FOLDER / f'{name}.parquet', out / PASSES_FOLDER / f'{name}.parquet'


def summary_path(out: Path, name: str) -> Path:
    """Return the per-tire summary Parquet path of output ``name`` in ``out``."""
    return out / SUMMARY_FOLDER / f'{name}.parquet'


def _write(out: Path, job: Job, result: dict) -> Outcome:
    # Here, in this process for either engine: the same figures and bytes from the same run.
    figures = bag_figures(result['cycles'], result['passes'], result['run'].health)
    paths = (*output_paths(out, job.name), summary_path(out, job.name))
    try:
        for path, data in zip(paths, (result['cycles'], result['passes'],
                                      summary_bytes(job.name, figures))):
            path.parent.mkdir(parents=True, exist_ok=True)
            with atomic_path(path) as staged:
                staged.write_bytes(data)
    except OSError as error:
        return Outcome(job, error=f'{job.bag}: cannot write {paths[0].parent}: '
                       f'{error.strerror or error}')
    return Outcome(job, result['run'], tuple(str(p) for p in paths), figures=figures)


def _failed(job: Job, error: str) -> Outcome:
    return Outcome(job, error=error)


def run_local(jobs: list[Job], out: Path,
              progress: Optional[Callable[[float], None]] = None,
              total: Optional[Callable[[float], None]] = None) -> Iterator[Outcome]:
    """Evaluate the jobs one after another here; yield each outcome as it is known."""
    for job in jobs:
        if job.error:
            yield _failed(job, job.error)
            continue
        result = evaluate_to_bytes(job.bag, job.setup, job.name, progress, total)
        yield _failed(job, result['error']) if 'error' in result else _write(out, job, result)


def _task(bag: str, setup: VehicleSetup, name: str) -> dict:
    # A Dask task: module-level so that it pickles by reference.
    return evaluate_to_bytes(bag, setup, name)


def local_cluster(workers: int):
    """Return a LocalCluster of ``workers`` single-threaded processes on 127.0.0.1 only."""
    import logging

    from distributed import LocalCluster
    # No dashboard; the scheduler's own HTTP server (health, metrics) would take port 8787 on
    # the host by default and warn when another cluster has it: a free port on 127.0.0.1.
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                        host='127.0.0.1', protocol='tcp', dashboard_address=None,
                        worker_dashboard_address=None, silence_logs=logging.ERROR,
                        scheduler_kwargs={'dashboard_address': '127.0.0.1:0'})


# How long the own local cluster may have no worker at all [s] before its tasks are failed.
NO_WORKER_GRACE = 60.0


class _Dead:
    """A task that cannot run: every worker of the own cluster is gone."""

    def __init__(self, future, reason: str) -> None:
        self.future = future
        self.reason = reason


def _while_workers_live(done, futures: dict, client) -> Iterator:
    """
    Yield the futures of ``done`` as they finish; a :class:`_Dead` for each left when none can.

    A worker process that cannot start (it fails to import the package, say) leaves the
    scheduler without workers and its tasks waiting forever: after ``NO_WORKER_GRACE`` s
    without any worker, the rest are reported as failed instead.
    """
    import time
    left = set(futures)
    alone_since = None
    while left:
        batch = done.next_batch(block=False) if done.count() else []
        for future in batch:
            left.discard(future)
            yield future
        if batch or not left:
            continue
        if client.scheduler_info().get('workers'):
            alone_since = None
        elif alone_since is None:
            alone_since = time.monotonic()
        elif time.monotonic() - alone_since > NO_WORKER_GRACE:
            for future in list(left):
                yield _Dead(future, f'no Dask worker alive for {NO_WORKER_GRACE:g} s (the '
                                    f'workers of the local cluster died or never started)')
            return
        time.sleep(0.1)


def run_dask(jobs: list[Job], out: Path, scheduler: Optional[str] = None, workers: int = 2,
             client=None) -> Iterator[Outcome]:
    """
    Evaluate one task per bag on Dask; yield each outcome as its task finishes.

    ``client`` is a connected ``distributed.Client`` to use (kept open); else ``scheduler`` is
    the address of a running scheduler; else a :func:`local_cluster` of ``workers`` runs for
    the duration of the call.
    """
    from distributed import as_completed, Client

    runnable = [job for job in jobs if not job.error]
    for job in jobs:
        if job.error:
            yield _failed(job, job.error)
    if not runnable:
        return
    cluster = None
    own = client is None
    if own and scheduler is None:
        cluster = local_cluster(workers)
        client = Client(cluster)
    elif own:
        try:
            client = Client(scheduler, timeout='10s')
        except (OSError, TimeoutError, ValueError) as error:
            raise ConnectionError(f'cannot reach the Dask scheduler {scheduler}: '
                                  f'{str(error).splitlines()[0] if str(error) else error}') \
                from None
    try:
        futures = {}
        for job in runnable:
            future = client.submit(_task, job.bag, job.setup, job.name, pure=False)
            futures[future] = job
        done = as_completed(futures)
        if cluster is not None:
            done = _while_workers_live(done, futures, client)
        for future in done:
            job = futures[getattr(future, 'future', future)]
            if isinstance(future, _Dead):
                yield _failed(job, f'{job.bag}: {future.reason}')
                continue
            try:
                result = future.result()
            except Exception as error:  # noqa: B902 -- a worker died or the task raised
                text = str(error).strip().splitlines()
                yield _failed(job, f'{job.bag}: the Dask task failed: '
                              f'{type(error).__name__}: {text[0] if text else ""}'.rstrip(': '))
            else:
                yield _failed(job, result['error']) if 'error' in result \
                    else _write(out, job, result)
            future.release()
    finally:
        if own:
            client.close()
        if cluster is not None:
            cluster.close()
