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
A live estimator, a recorder of its outputs and a replay into it, as separate processes.

What the fixtures of :mod:`rubberfric_ros.testing.plugin` hand to a test. The estimator is the
installed ``estimator`` executable started with ``autostart: false`` and driven through its
lifecycle services to *active* by a client in the test process (rclpy, imported only here, when
a test starts one); recorder and replay are the installed ``record`` and ``replay``. Every
process gets localhost-only discovery and the test's own domain id, and all are stopped by
process id when the test ends, passed or failed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import itertools
from pathlib import Path
import threading
import time
from typing import Callable, Mapping, Optional, Sequence

from rubberfric_ros.testing.processes import (Children, installed_executable, QUEUE_DEPTH,
                                              queue_parameters)

__all__ = ['OUTPUT_TYPES', 'LiveEstimator', 'Recorder', 'start_estimator', 'start_recorder',
           'replay', 'answered', 'Lifecycle']

OUTPUT_TYPES = {
    'contact_wrench': 'geometry_msgs/msg/WrenchStamped',
    'tread_wrench': 'geometry_msgs/msg/WrenchStamped',
    'friction': 'rubberfric_msgs/msg/FrictionEstimate',
    'tread_friction': 'rubberfric_msgs/msg/FrictionEstimate',
}
SHARED_INPUTS = ('/wheel_speed', '/vehicle_velocity', '/steering')
_COUNTER = itertools.count()


def answered(executor, send: Callable, what: str, *, timeout: float = 20.0,
             attempt: float = 2.0, settled: Optional[Callable[[], bool]] = None):
    """
    Send a service request with ``send()`` until it is answered; return the response.

    Between participants a request, or its response, is lost while discovery is still matching
    the service's endpoints (Fast DDS waits 100 ms for the client's response reader, then drops
    the response), so a request unanswered after ``attempt`` [s] is sent again, for ``timeout``
    [s] in all. For a request that must not be repeated once done (a lifecycle transition),
    ``settled()`` says whether the lost one took effect; then None is returned. A late answer
    to a request given up goes to its cancelled future, which nobody reads.
    """
    deadline = time.monotonic() + timeout
    while True:
        future = send()
        executor.spin_until_future_complete(future, timeout_sec=attempt)
        if future.done():
            return future.result()
        future.cancel()
        if settled is not None and settled():
            return None
        assert time.monotonic() < deadline, f'no answer from {what}'


class Lifecycle:
    """A client of one managed node's ``get_state`` and ``change_state``, in its own context."""

    def __init__(self, node_name: str, domain_id: int) -> None:
        """Create the context (``domain_id``), a client node and the two service clients."""
        import rclpy
        from lifecycle_msgs.srv import ChangeState, GetState
        self._rclpy = rclpy
        self.node_name = node_name
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node(f'rubberfric_test_lifecycle_{next(_COUNTER)}',
                                      context=self.context)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._get = self.node.create_client(GetState, f'{node_name}/get_state')
        self._change = self.node.create_client(ChangeState, f'{node_name}/change_state')
        self._types = (GetState, ChangeState)
        self.counts: dict = {}
        self._subscriptions: list = []

    def count(self, topics: Mapping[str, str]) -> None:
        """Count the messages on ``topics`` (name -> type) from now on, as they arrive."""
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rubberfric_ros.bag.replay import message_class
        qos = QoSProfile(depth=QUEUE_DEPTH, reliability=ReliabilityPolicy.RELIABLE)
        for topic, msgtype in topics.items():
            self.counts[topic] = 0

            def seen(_data, _topic=topic):
                self.counts[_topic] += 1
            self._subscriptions.append(self.node.create_subscription(
                message_class(msgtype), topic, seen, qos, raw=True))

    def wait_matched(self, timeout: float, alive: Callable[[], bool]) -> None:
        """Wait until every counting subscription sees its publisher (AssertionError if not)."""
        # The outputs are volatile: a count that matched late would miss the first ones and
        # wait for them until its timeout.
        deadline = time.monotonic() + timeout
        while any(sub.get_publisher_count() == 0 for sub in self._subscriptions):
            if time.monotonic() > deadline or not alive():
                missing = [sub.topic_name for sub in self._subscriptions
                           if sub.get_publisher_count() == 0]
                raise AssertionError(f'no publisher matched {", ".join(missing)} within '
                                     f'{timeout:.0f} s')
            self.executor.spin_once(timeout_sec=0.05)

    def wait_counts(self, least: int, timeout: float, alive: Callable[[], bool],
                    suffix: str = '') -> bool:
        """
        Spin until every counted topic ending in ``suffix`` has ``least`` messages.

        Returns whether it did within ``timeout`` [s] while ``alive()``.
        """
        deadline = time.monotonic() + timeout
        while min((n for t, n in self.counts.items() if t.endswith(suffix)),
                  default=least) < least:
            if time.monotonic() > deadline or not alive():
                return False
            self.executor.spin_once(timeout_sec=0.05)
        return True

    def state(self, timeout: float = 20.0) -> str:
        """Return the node's lifecycle state label (``unconfigured``, ``active``, ...)."""
        get_state, _ = self._types
        response = answered(self.executor, lambda: self._get.call_async(get_state.Request()),
                            f'{self.node_name}/get_state', timeout=timeout)
        return response.current_state.label

    def wait_for_services(self, timeout: float, alive: Callable[[], bool]) -> None:
        """Wait until both services are discovered (AssertionError on timeout or death)."""
        deadline = time.monotonic() + timeout
        while not (self._get.service_is_ready() and self._change.service_is_ready()):
            assert alive(), f'{self.node_name} exited before its lifecycle services appeared'
            assert time.monotonic() < deadline, \
                f'no lifecycle services of {self.node_name} within {timeout:g} s'
            self.executor.spin_once(timeout_sec=0.1)

    def transition(self, label: str, goal: str, timeout: float = 30.0) -> None:
        """Trigger transition ``label`` (configure, activate, ...) and check state ``goal``."""
        from lifecycle_msgs.msg import Transition
        _, change_state = self._types
        ids = {'configure': Transition.TRANSITION_CONFIGURE,
               'activate': Transition.TRANSITION_ACTIVATE,
               'deactivate': Transition.TRANSITION_DEACTIVATE,
               'shutdown': Transition.TRANSITION_INACTIVE_SHUTDOWN}
        request = change_state.Request()
        request.transition.id = ids[label]
        response = answered(self.executor, lambda: self._change.call_async(request),
                            f'{self.node_name}/change_state {label}', timeout=timeout,
                            settled=lambda: self.state() == goal)
        assert response is None or response.success, f'{self.node_name}: {label} refused'
        state = self.state()
        assert state == goal, f'{self.node_name}: {state} after {label}, expected {goal}'

    def close(self) -> None:
        """Destroy the client node and shut its context down."""
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


@dataclass
class LiveEstimator:
    """
    A running estimator: its node, tires, topics, the parameters it runs with.

    ``tires`` is ``('',)`` for a node serving one tire (topics without a tire prefix).
    """

    node: str
    tires: tuple
    params: Optional[Path]
    inputs: list
    outputs: dict = field(default_factory=dict)
    name: str = 'estimator'
    children: Optional[Children] = None
    lifecycle: Optional[Lifecycle] = None

    def state(self) -> str:
        """Return its lifecycle state now."""
        return self.lifecycle.state()

    def log(self, lines: int = 20) -> str:
        """Return the last lines of its log."""
        return self.children.log(self.name, lines)

    def alive(self) -> bool:
        """Return whether its process still runs."""
        proc = self.children.procs.get(self.name)
        return proc is not None and proc[0].poll() is None

    def answered(self) -> dict:
        """Return the friction messages received so far per friction topic."""
        return {t: n for t, n in self.lifecycle.counts.items() if t.endswith('/friction')}

    def seen(self) -> dict:
        """Return the messages received so far per output topic (all of them)."""
        return dict(self.lifecycle.counts)

    def take(self) -> None:
        """Count what arrived (spin the client once, at most 50 ms)."""
        self.lifecycle.executor.spin_once(timeout_sec=0.05)

    def wait_answered(self, cycles: int, timeout: float = 300.0) -> None:
        """
        Wait until every tire's ``friction`` topic carried ``cycles`` messages in all.

        The node answers each wheel-speed message with exactly one friction message per tire,
        so after a replay of N wheel-speed messages this returns once the node is done with
        them, however slow the machine (AssertionError after ``timeout`` [s] or if it died).
        """
        if not self.lifecycle.wait_counts(cycles, timeout, self.alive, '/friction'):
            raise AssertionError(f'{self.node} answered {self.answered()} of {cycles} cycles '
                                 f'within {timeout:g} s\n--- estimator log ---\n{self.log()}')


def _layout(params: Optional[Path], parameters: Mapping,
            node: Optional[str]) -> tuple[str, tuple, bool]:
    """
    Return (the node's fully qualified name, its tires, whether a tire steers).

    A file of one node per tire (``/<tire>/estimator``, a bag's params.yaml) needs ``node`` to
    say which one to start: one tire, named by its namespace.
    """
    from rubberfric_ros.core.estimation.vehicle import tire_parameters
    values: dict = {}
    fqn = node or '/estimator'
    if params is not None:
        from rubberfric_ros.analysis.paramfile import vehicle_setup
        setup = vehicle_setup(params)
        if node is None and len(setup.nodes) != 1:
            raise ValueError(f'{params} configures {len(setup.nodes)} nodes '
                             f'({", ".join(setup.nodes)}); say which with node=')
        fqn = node or setup.nodes[0]
        if fqn not in setup.nodes:
            raise ValueError(f'{params} configures no node {fqn} (it has '
                             f'{", ".join(setup.nodes)})')
        if setup.layout == 'vehicle':
            values.update(setup.values)
            values.update(setup.node[fqn])
        else:
            tire = fqn.rsplit('/', 1)[0].strip('/')
            values.update(tire_parameters(setup.values, setup.tires)[tire] if tire
                          else setup.values)
    values.update(parameters)
    tires = tuple(values.get('tires') or ())
    per_tire = tire_parameters({k: v for k, v in values.items() if k != 'tires'}, tires)
    steers = any(v.get('steering_joint', '') for v in per_tire.values())
    return fqn, tires or ('',), steers


def _value(value) -> str:
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, (list, tuple)):
        return '[' + ', '.join(_value(v) for v in value) + ']'
    return str(value)


def start_estimator(children: Children, work: Path, domain_id: int,
                    params: Optional[Path] = None, parameters: Optional[Mapping] = None,
                    sim_time: bool = False, timeout: float = 60.0, name: str = 'estimator',
                    node: Optional[str] = None) -> LiveEstimator:
    """
    Start the installed estimator and drive it to *active*; return its handle.

    ``params`` a parameters file (the node named in it is started, e.g. ``/estimator`` of a
    ``vehicle.yaml``; ``node``, e.g. ``/fl/estimator``, picks one of a file with a node per tire,
    whose shared inputs are then remapped to the root as the bags have them), ``parameters``
    overrides (ROS names, ``-p name:=value``); its input and output queues hold a whole bag and
    the inputs are reliable, so a slow machine loses nothing.
    """
    parameters = dict(parameters or {})
    params = Path(params) if params is not None else None
    fqn, tires, steers = _layout(params, parameters, node)
    prefix = fqn.rsplit('/', 1)[0]
    node_name = fqn.rsplit('/', 1)[1]

    def topic(tire: str, kind: str) -> str:
        return f'{prefix}/{tire}/{kind}' if tire else f'{prefix}/{kind}'
    shared = [t for t in SHARED_INPUTS if steers or t != '/steering']
    # In a namespace of its own (one tire) the node reads the shared inputs at the root.
    inputs = list(shared) + [topic(t, 'tread_deformation') for t in tires]
    outputs = {topic(t, kind): msgtype for t in tires for kind, msgtype in OUTPUT_TYPES.items()}
    queues = queue_parameters(work / f'{name}_queues.yaml', fqn, inputs, list(outputs))
    argv = [installed_executable('estimator'), '--ros-args']
    if prefix:
        argv += ['-r', f'__ns:={prefix}']
        for shared_topic in (*SHARED_INPUTS, '/odometry'):
            argv += ['-r', f'{shared_topic[1:]}:={shared_topic}']
    argv += ['-r', f'__node:={node_name}']
    if params is not None:
        argv += ['--params-file', str(params)]
    argv += ['--params-file', str(queues), '-p', 'autostart:=false']
    if sim_time:
        argv += ['-p', 'use_sim_time:=true']
    for key, value in parameters.items():
        argv += ['-p', f'{key}:={_value(value)}']
    children.start(name, argv)
    live = LiveEstimator(fqn, tires, params, inputs, outputs, name, children)
    live.lifecycle = Lifecycle(fqn, domain_id)
    try:
        live.lifecycle.wait_for_services(timeout, live.alive)
        live.lifecycle.transition('configure', 'inactive', timeout)
        live.lifecycle.transition('activate', 'active', timeout)
        # Every output is counted: a recorder is stopped once it holds what this client saw.
        live.lifecycle.count(outputs)
        live.lifecycle.wait_matched(timeout, live.alive)
    except AssertionError as error:
        raise AssertionError(f'{error}\n--- estimator log ---\n{live.log()}') from None
    return live


class Recorder:
    """
    A running ``record`` of some topics into a bag folder.

    ``reference()`` returns the counts per topic another subscriber has seen (a live estimator's
    :meth:`LiveEstimator.seen`) and ``spin()`` lets that subscriber take what arrived: the
    recorder is stopped only once it holds as many messages as the reference on every topic
    both have, however slowly its own deliveries arrive on a loaded machine.
    """

    def __init__(self, children: Children, path: Path, name: str, proc,
                 reference: Optional[Callable[[], dict]] = None,
                 spin: Optional[Callable[[], None]] = None) -> None:
        """Hold the child ``name`` writing bag folder ``path``; read its stdout lines."""
        self.children = children
        self.path = path
        self.name = name
        self.reference = reference
        self.spin = spin or (lambda: time.sleep(0.05))
        self.ready = threading.Event()
        self._proc = proc
        self._counts: dict = {}
        self._reported = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self._proc.stdout:
            words = line.split()
            if line.strip() == 'record: ready':
                self.ready.set()
            elif words[:2] == ['record:', 'received']:
                counts = dict(w.rsplit('=', 1) for w in words[2:])
                with self._reported:
                    self._counts = {t: int(n) for t, n in counts.items()}
                    self._reported.notify_all()

    def received(self, timeout: float = 10.0) -> dict:
        """Ask the recorder (SIGUSR1) for its counts per topic; return them ({} if no answer)."""
        import signal
        with self._reported:
            self._counts = {}
            if self._proc.poll() is not None:
                return {}
            self._proc.send_signal(signal.SIGUSR1)
            self._reported.wait_for(lambda: bool(self._counts), timeout)
            return dict(self._counts)

    def wait_complete(self, timeout: float = 120.0) -> None:
        """Wait until the recorder holds what the reference saw (AssertionError if not)."""
        if self.reference is None:
            return
        deadline = time.monotonic() + timeout
        while True:
            self.spin()
            want = self.reference()
            have = self.received()
            short = {t: (have.get(t, 0), n) for t, n in want.items()
                     if t in have and have[t] < n}
            if have and not short:
                return
            if time.monotonic() > deadline or self._proc.poll() is not None:
                raise AssertionError(
                    f'the recorder holds fewer messages than were published (topic: '
                    f'(recorded, seen)): {short or "no answer"}: {self.children.log(self.name)}')

    def stop(self, timeout: float = 60.0) -> Path:
        """
        Stop the recorder with SIGINT, once it holds the reference's messages; return its bag.

        Call it once the outputs are complete (the replay fixture waits for the estimator to
        have answered every wheel-speed message of the bag); the recorder then closes the bag
        (MCAP summary, ``metadata.yaml``).
        """
        import signal
        self.wait_complete(max(timeout, 120.0))
        code = self.children.stop(self.name, timeout, signal.SIGINT)
        assert code == 0, f'record exited with {code}: {self.children.log(self.name)}'
        return self.path


def start_recorder(children: Children, path: Path, topics: Mapping[str, str],
                   timeout: float = 60.0, name: str = 'record',
                   estimator: Optional[LiveEstimator] = None) -> Recorder:
    """
    Record ``topics`` (name -> type) into bag folder ``path``; return once it is ready.

    Ready means every topic is subscribed and has a publisher. With ``estimator`` the recorder
    is stopped only once it holds every output of it the test's own client received.
    """
    import subprocess as sp
    types = [a for t, msgtype in topics.items() for a in ('--type', f'{t}={msgtype}')]
    proc = children.start(name, [installed_executable('record'), str(path), *topics, *types,
                                 '--wait-publishers', '--depth', str(QUEUE_DEPTH)],
                          stdout=sp.PIPE)
    recorder = Recorder(children, path, name, proc,
                        estimator.seen if estimator is not None else None,
                        estimator.take if estimator is not None else None)
    deadline = time.monotonic() + timeout
    while not recorder.ready.wait(0.1):
        if time.monotonic() > deadline or proc.poll() is not None:
            raise AssertionError(f'the recorder was not ready within {timeout:g} s: '
                                 f'{children.log(name)}')
    return recorder


def replay(children: Children, bag: Path, topics: Sequence[str], rate: float = 1.0,
           clock: bool = False, timeout: float = 600.0, name: str = 'replay',
           meanwhile: Optional[Callable[[], None]] = None) -> None:
    """
    Publish ``topics`` of ``bag`` with their timing scaled by ``rate``; return when done.

    It starts once each topic has a subscriber (at most 60 s); with ``clock`` it also
    publishes ``/clock`` (for ``use_sim_time``). AssertionError with its log when it fails.
    ``meanwhile()`` is called repeatedly while it runs (to take what arrives).
    """
    argv = [installed_executable('replay'), str(bag), '--rate', str(rate), '--topics', *topics,
            '--wait-timeout', '60', '--quiet']
    for topic in topics:
        argv += ['--wait-for', f'{topic}=1']
    if clock:
        argv.append('--clock')
    proc = children.start(name, argv)
    deadline = time.monotonic() + timeout
    while proc.poll() is None and time.monotonic() < deadline:
        if meanwhile is not None:
            meanwhile()
        else:
            time.sleep(0.05)
    code = proc.poll()
    log = children.log(name)
    children.stop(name)
    assert code == 0, f'replay of {bag} failed ({code}): {log}'
