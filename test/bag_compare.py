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
Compare two bags, or two YAML files, by their decoded values within a stated tolerance.

A bag regenerated with the same command and seed is the same bag, but not always the same bytes:
numpy's vectorised math (SIMD exp, log, sin, sum order) differs in the last bit between CPUs, and
the world integrates thousands of steps, so a double can differ by a few ulps. Measured across an
Intel and an AMD EPYC machine on the bundled bags: at most 4e-12 relative to a field's own size
(tread profiles), 1e-13 on contact lengths, 5e-15 on forces; topics, types, counts, order and
stamps identical. The tolerance below is three orders of magnitude above that and ten orders below
any change a generator edit would make (a sensor noise level, a seed, a law).
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
from pathlib import Path

import numpy as np
from rubberfric_ros.bag.reader import read_messages
import yaml

#: Relative tolerance on a float, against the largest magnitude of its field in that message.
RTOL = 1e-9
#: Absolute floor, for fields that are zero in one bag and a rounding residue in the other.
ATOL = 1e-15


def _fields(message, prefix: str = '') -> dict:
    if dataclasses.is_dataclass(message):
        out = {}
        for field in dataclasses.fields(message):
            if field.name != '__msgtype__':
                out.update(_fields(getattr(message, field.name), f'{prefix}{field.name}.'))
        return out
    if isinstance(message, (list, tuple)) and message and dataclasses.is_dataclass(message[0]):
        out = {}
        for index, item in enumerate(message):
            out.update(_fields(item, f'{prefix}{index}.'))
        return out
    return {prefix.rstrip('.'): message}


def _close(a, b) -> bool:
    if type(a) is float and type(b) is float:
        # Most fields are scalars: the same test without numpy's per-call cost.
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return abs(a - b) <= RTOL * max(abs(a), abs(b)) + ATOL
    if type(a) in (int, str, bool) and type(a) is type(b):
        return a == b
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype.kind != b.dtype.kind:
        return False
    if a.dtype.kind not in 'fc':
        return bool(np.array_equal(a, b))
    if not np.array_equal(np.isnan(a), np.isnan(b)):
        return False
    a, b = a[~np.isnan(a)], b[~np.isnan(b)]
    scale = max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)))
    return bool(np.all(np.abs(a - b) <= RTOL * scale + ATOL))


def differences(bag_a: Path, bag_b: Path, limit: int = 5) -> list[str]:
    """Return the first ``limit`` differences between two bags' messages, as lines."""
    out = []
    pairs = itertools.zip_longest(read_messages(bag_a), read_messages(bag_b))
    for index, (a, b) in enumerate(pairs):
        if a is None or b is None:
            out.append(f'message {index}: one bag ends here, the other goes on')
            return out
        (topic_a, stamp_a, message_a), (topic_b, stamp_b, message_b) = a, b
        if (topic_a, stamp_a) != (topic_b, stamp_b):
            out.append(f'message {index}: {topic_a} at {stamp_a} ns against '
                       f'{topic_b} at {stamp_b} ns')
        else:
            fields_a, fields_b = _fields(message_a), _fields(message_b)
            if fields_a.keys() != fields_b.keys():
                out.append(f'message {index} on {topic_a}: fields differ')
            for name in fields_a.keys() & fields_b.keys():
                if not _close(fields_a[name], fields_b[name]):
                    out.append(f'message {index} on {topic_a}: {name} '
                               f'{fields_a[name]!r} against {fields_b[name]!r}')
        if len(out) >= limit:
            return out
    return out


def _tree_differences(a, b, where: str) -> list[str]:
    if isinstance(a, str) and isinstance(b, str) and a[:1] in '{[' and b[:1] in '{[':
        try:
            a, b = json.loads(a), json.loads(b)
        except ValueError:
            pass
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return [f'{where}: keys {sorted(a.keys() ^ b.keys())} in one file only']
        return [line for key in a for line in _tree_differences(a[key], b[key], f'{where}.{key}')]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f'{where}: {len(a)} items against {len(b)}']
        return [line for index, (x, y) in enumerate(zip(a, b))
                for line in _tree_differences(x, y, f'{where}[{index}]')]
    numbers = (int, float)
    if isinstance(a, numbers) and isinstance(b, numbers) and not isinstance(a, bool) \
            and not isinstance(b, bool):
        if isinstance(a, int) and isinstance(b, int):
            return [] if a == b else [f'{where}: {a} against {b}']
        if math.isclose(a, b, rel_tol=RTOL, abs_tol=ATOL) or (math.isnan(a) and math.isnan(b)):
            return []
        return [f'{where}: {a!r} against {b!r}']
    return [] if a == b else [f'{where}: {a!r} against {b!r}']


def yaml_differences(file_a: Path, file_b: Path) -> list[str]:
    """Return the differences of two YAML files' values (JSON strings compared as values)."""
    return _tree_differences(yaml.safe_load(Path(file_a).read_text()),
                             yaml.safe_load(Path(file_b).read_text()), Path(file_a).name)
