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
The in-process node of the tests: a node in a context of its own, driven by its callbacks.

Calling the subscription callbacks with messages (instead of publishing them over DDS) makes a
test exact and independent of the machine's speed; each of the node's publishers is wrapped, so
what the node published is recorded in order. :class:`Captured` keeps it as text (the node
reuses its cycle messages) and forwards it to the middleware; :class:`NodeHarness`, the same
node for the robustness suites, hands each message's outputs back as messages. One harness:
the processes of the live tests are the test kit's (``rubberfric_ros.testing``).
"""

from __future__ import annotations

import itertools
from typing import Optional

import rclpy
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rubberfric_ros.node.estimator_node import EstimatorNode
# The service-call retry the plugin's lifecycle client uses too (one implementation).
from rubberfric_ros.testing.live import answered  # noqa: F401

_COUNTER = itertools.count()


class Captured:
    """A node built in a context of its own; its callbacks by topic, its publishes recorded."""

    def __init__(self, parameters: dict, namespace: str = '', cli_args=None,
                 name: str = 'estimator', as_text: bool = True, forward: bool = True) -> None:
        """
        Build the node (a namespace of its own unless ``namespace``) with ``parameters``.

        ``as_text``: record each output as its text (else the message object, valid until the
        node publishes on that topic again); ``forward``: also hand it to the middleware.
        """
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.as_text = as_text
        self.forward = forward
        self.node = EstimatorNode(
            name, context=self.context, namespace=namespace or f'/m{next(_COUNTER)}',
            parameter_overrides=[Parameter(k, value=v) for k, v in parameters.items()],
            cli_args=cli_args)
        self.prefix = self.node.get_namespace().rstrip('/')
        self.out: list[tuple[str, object]] = []
        self._wrapped: set = set()
        self.refresh()

    def refresh(self) -> None:
        """Take the node's current subscriptions and publishers (after a lifecycle change)."""
        self.callbacks = {s.topic_name[len(self.prefix):]: s.callback
                          for s in self.node.subscriptions}
        for publisher in self.node.publishers:
            if id(publisher) not in self._wrapped:
                self._wrapped.add(id(publisher))
                self._record(publisher)

    def _record(self, publisher) -> None:
        topic = publisher.topic_name
        original = publisher.publish

        def publish(msg, _topic=topic, _original=original, _type=publisher.msg_type):
            # Serialised outputs are read back; reused messages are kept as text, not objects.
            shown = deserialize_message(msg, _type) if isinstance(msg, bytes) else msg
            self.out.append((_topic[len(self.prefix):] if _topic.startswith(self.prefix)
                             else _topic, str(shown) if self.as_text else shown))
            if self.forward:
                _original(msg)
        publisher.publish = publish

    def send(self, topic: str, msg) -> None:
        if topic in self.callbacks:
            self.callbacks[topic](msg)

    def cycle(self, msg) -> None:
        """Send a wheel speed and complete its cycle at once (what the flush timer does)."""
        Captured.send(self, '/wheel_speed', msg)
        self.node.flush()

    def close(self) -> None:
        self.node.destroy_node()
        self.context.try_shutdown()


class NodeHarness(Captured):
    """
    The node at the root namespace, one message at a time: each send returns its outputs.

    Outputs are kept as messages and not forwarded (the robustness suites send tens of
    thousands of messages and look at each batch; serialising them for nobody costs time).
    """

    def __init__(self, parameters: Optional[dict] = None, name: str = 'estimator',
                 forward: bool = False) -> None:
        super().__init__(parameters or {}, namespace='/', name=name, as_text=False,
                         forward=forward)

    def send(self, topic: str, msg) -> list[tuple[str, object]]:
        """
        Call the callback of ``topic`` (relative name) with ``msg``; return what it sent.

        A wheel speed's cycle is then completed at once (``node.flush()``, what the node's
        flush timer does when the inputs stop): a cycle may wait for the velocity sample after
        its stamp, which these tests, feeding one message at a time, do not send.
        """
        start = len(self.out)
        self.callbacks['/' + topic](msg)
        if topic == 'wheel_speed':
            self.node.flush()
        out = self.out[start:]
        # Keep memory flat over tens of thousands of messages: the tests look at each batch.
        del self.out[start:]
        return out

    def diagnostic_status(self):
        """Publish the node's diagnostics once; return its (single) DiagnosticStatus."""
        start = len(self.out)
        self.node.publish_diagnostics()
        arrays = [m for t, m in self.out[start:] if t == '/diagnostics']
        del self.out[start:]
        assert arrays, 'publish_diagnostics published nothing on /diagnostics'
        (status,) = arrays[-1].status
        return status

    def diagnostics(self) -> dict[str, str]:
        """Publish the node's diagnostics once; return the key/values it published."""
        return {kv.key: kv.value for kv in self.diagnostic_status().values}
