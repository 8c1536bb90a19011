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
``rubberfric evaluate`` without ROS: decoding, parameters files, the tables, errors, bad bags.

The node-parity test (live nodes fed the same bag) is in test_evaluate_parity.py, the Dask
engine in test_evaluate_dask.py.
"""

import fcntl
import io
import json
import math
import os
from pathlib import Path
import pty
import shutil
import struct
import subprocess
import sys
import termios

from conftest import REPO_ROOT
import numpy as np
import pyarrow.parquet as pq
import pytest
from rosbags.rosbag2 import Reader
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
from rubberfric_ros.analysis import offline
from rubberfric_ros.analysis.batch import plan
from rubberfric_ros.analysis.paramfile import (load_parameter_file, ParameterFileError,
                                               scalar_value, vehicle_setup)
from rubberfric_ros.analysis.rawcdr import CdrError, decoder_for
from rubberfric_ros.analysis.truth import read_truth
from rubberfric_ros.bag import messages as m
from rubberfric_ros.bag.msgdefs import typestore, typestore_for
from rubberfric_ros.bag.reader import iter_raw, read_messages
from rubberfric_ros.bag.writer import write_bag
from rubberfric_ros.core.estimation.estimator import EstimatorConfig, FRICTION_FIELD_NAMES

BAGS = REPO_ROOT / 'bags'
BUNDLED = sorted(p for p in BAGS.iterdir() if (p / 'metadata.yaml').is_file())
BAG = BAGS / 'braking_in_turn'
TIRES = ('fl', 'fr', 'rl', 'rr')


def _equal(fast, reference, path='msg'):
    """Assert a decoded message equals rosbags' field by field, floats bit for bit."""
    if hasattr(reference, '__dataclass_fields__'):
        assert fast._fields == tuple(n for n in reference.__dataclass_fields__
                                     if n in fast._fields), path
        for name in fast._fields:
            _equal(getattr(fast, name), getattr(reference, name), f'{path}.{name}')
    elif isinstance(reference, np.ndarray):
        assert isinstance(fast, tuple), path
        assert np.asarray(fast, dtype=reference.dtype).tobytes() == reference.tobytes(), path
    elif isinstance(reference, list):
        assert isinstance(fast, list) and len(fast) == len(reference), path
        for k, (a, b) in enumerate(zip(fast, reference)):
            _equal(a, b, f'{path}[{k}]')
    elif isinstance(reference, float):
        assert type(fast) is float, path
        assert np.float64(fast).tobytes() == np.float64(reference).tobytes(), path
    else:
        assert type(fast) is type(reference) and fast == reference, (path, fast, reference)


@pytest.mark.parametrize('bag', BUNDLED, ids=lambda p: p.name)
def test_the_fast_decoder_gives_rosbags_values_for_every_bundled_message(bag):
    with Reader(bag) as reader:
        decoders = {c.id: decoder_for(c.msgtype, get_types_from_msg(c.msgdef.data, c.msgtype))
                    for c in reader.connections}
        # The reference reads each message by the definition the bag recorded it with: a bag
        # of an earlier FrictionEstimate (fewer fields at its end) is read as it was written.
        store = get_typestore(Stores.ROS2_JAZZY)
        recorded: dict = {}
        for c in reader.connections:
            recorded.update(get_types_from_msg(c.msgdef.data, c.msgtype))
        store.register(recorded)
        count = 0
        for connection, _, data in reader.messages():
            data = bytes(data)
            # rosbags with the bag's own schema (a bag written before a message gained fields).
            reference = typestore_for(connection.msgtype, connection.msgdef.data
                                      ).deserialize_cdr(data, connection.msgtype)
            _equal(decoders[connection.id](data), reference)
            count += 1
        assert count == sum(c.msgcount for c in reader.connections) > 9000


def test_the_fast_decoder_handles_odd_strings_empty_arrays_and_big_endian():
    store = typestore()
    types = store.fielddefs
    joint = decoder_for(m.JOINT_STATE, types)
    cases = [m.joint_state(5, [], frame_id=''),
             m.joint_state(1_767_225_600_123_456_789, ['a', 'bé', 'ccc', '日本'],
                           position=[0.1, -0.0, math.inf, math.nan], frame_id='odd'),
             m.joint_state(7, ['x'], velocity=[1.5], frame_id='xy')]
    for msg in cases:
        for little in (True, False):
            data = bytes(store.serialize_cdr(msg, m.JOINT_STATE, little_endian=little))
            _equal(joint(data), store.deserialize_cdr(data, m.JOINT_STATE))
    tread = decoder_for(m.TREAD_DEFORMATION, types)
    msg = m.tread_deformation(3, 0.1, 0.0, 0.003, [1e-5] * 3, [], 2.5e-11, 'f')
    data = bytes(store.serialize_cdr(msg, m.TREAD_DEFORMATION))
    _equal(tread(data), store.deserialize_cdr(data, m.TREAD_DEFORMATION))
    with pytest.raises(CdrError, match='truncated'):
        tread(data[:-9])
    with pytest.raises(CdrError, match='encapsulation'):
        tread(b'\x00\x07' + data[2:])


# -- Parameters files --------------------------------------------------------------------------

def test_scalars_are_typed_as_rcl_types_them():
    # rclpy's answers for these texts (checked against rclpy in test_evaluate_parity.py).
    cases = {'1e5': 1e5, '2e-05': 2e-05, '1962': 1962, '.inf': math.inf, '-.inf': -math.inf,
             'yes': True, 'y': True, 'On': True, 'off': False, '0x10': 16, '010': 8, '08': 8.0,
             '1_000': '1_000', 'tRue': 'tRue', '5.': 5.0, '+.5e-3': 5e-4, 'Infinity': math.inf,
             '12345678901234567890': 1.2345678901234567e19, '~': '~', 'null': 'null',
             '0.1e': '0.1e', '0x1p3': 8.0}
    for text, expected in cases.items():
        value = scalar_value(text, False)
        assert value == expected and type(value) is type(expected), (text, value)
    assert math.isnan(scalar_value('.nan', False)) and math.isnan(scalar_value('nan', False))
    assert scalar_value('1.0', True) == '1.0'


def test_wildcards_apply_in_file_order_and_a_repeated_name_merges_into_its_first(tmp_path):
    path = tmp_path / 'p.yaml'
    path.write_text('/fl/estimator:\n  ros__parameters:\n    a: fqn\n    c: fqn\n'
                    '/**:\n  ros__parameters:\n    a: all\n    b: all\n'
                    '/fl/estimator:\n  ros__parameters:\n    c: again\n    g: {x: 1}\n'
                    '/fl/*:\n  ros__parameters:\n    b: fl_any\n    g.y: 2\n'
                    '/*/x/estimator:\n  ros__parameters:\n    z: deep\n')
    pfile = load_parameter_file(path)
    assert pfile.node_parameters('/fl/estimator') == {'a': 'all', 'c': 'again', 'b': 'fl_any',
                                                      'g.x': 1, 'g.y': 2}
    assert pfile.node_parameters('/estimator') == {'a': 'all', 'b': 'all'}
    assert pfile.node_parameters('/fl/x/estimator') == {'a': 'all', 'b': 'all', 'z': 'deep'}


def _vehicle_yaml(per_tire: Path, out: Path) -> Path:
    """Write the one-node form of a per-tire params.yaml (shared values unprefixed)."""
    pfile = load_parameter_file(per_tire)
    values = {t: pfile.node_parameters(f'/{t}/estimator') for t in TIRES}
    shared = {k: v for k, v in values['fl'].items()
              if all(values[t].get(k) == v for t in TIRES)}
    lines = ['/**:', '  ros__parameters:', f'    tires: [{", ".join(TIRES)}]']
    lines += [f'    {k}: {v!r}' for k, v in shared.items()]
    for t in TIRES:
        lines.append(f'    {t}:')
        lines += [f'      {k}: {v!r}' for k, v in values[t].items() if k not in shared]
    out.write_text('\n'.join(lines) + '\n')
    return out


def test_both_layouts_give_each_tire_the_config_of_its_node(tmp_path):
    per_tire = vehicle_setup(BAG / 'params.yaml')
    assert per_tire.layout == 'per-tire' and per_tire.tires == TIRES
    vehicle = vehicle_setup(_vehicle_yaml(BAG / 'params.yaml', tmp_path / 'vehicle.yaml'))
    assert vehicle.layout == 'vehicle' and vehicle.tires == TIRES
    a, b = per_tire.estimator(), vehicle.estimator()
    pfile = load_parameter_file(BAG / 'params.yaml')
    for tire in TIRES:
        expected = EstimatorConfig.from_parameters(pfile.node_parameters(f'/{tire}/estimator'))
        assert a.channels[tire].config == expected == b.channels[tire].config


def test_a_parameters_file_without_an_estimator_is_one_clear_line(tmp_path):
    path = tmp_path / 'other.yaml'
    path.write_text('/planner:\n  ros__parameters:\n    speed: 1.0\n')
    with pytest.raises(ParameterFileError, match='no estimator node'):
        vehicle_setup(path)
    path.write_text('/estimator:\n  ros__parameters:\n    tires: fl\n')
    with pytest.raises(ParameterFileError, match='tires must be a list'):
        vehicle_setup(path)
    path.write_text('/estimator: [1, 2\n')
    with pytest.raises(ParameterFileError, match='not YAML'):
        vehicle_setup(path)


# -- One bag through the estimator --------------------------------------------------------------

@pytest.fixture(scope='module')
def evaluated(bundled_offline):
    """Return the run and both tables of one bundled bag evaluated in memory."""
    # evaluate_to_bytes, shared per session with test_evaluate_parity's offline rows.
    result = bundled_offline(BAG.name, 'params.yaml')
    return (result['run'], pq.read_table(io.BytesIO(result['cycles'])),
            pq.read_table(io.BytesIO(result['passes'])))


def test_every_tire_has_one_row_per_wheel_speed_message_with_its_stamp(evaluated):
    run, cycles, passes = evaluated
    wheel = [s for _, _, s, _ in iter_raw(BAG, ['/wheel_speed'])]
    tire = np.array(cycles['tire'].to_pylist())
    stamps = cycles['stamp_ns'].to_numpy()
    for t in TIRES:
        assert stamps[tire == t].tolist() == wheel
    assert run.cycles == cycles.num_rows == 4 * len(wheel)
    treads = {t: [s for _, _, s, _ in iter_raw(BAG, [f'/{t}/tread_deformation'])] for t in TIRES}
    ptire = np.array(passes['tire'].to_pylist())
    for t in TIRES:
        assert passes['stamp_ns'].to_numpy()[ptire == t].tolist() == treads[t]


def test_the_columns_have_units_and_cover_every_friction_field(evaluated):
    _, cycles, passes = evaluated
    assert tuple(cycles.schema.names) == tuple(c for c, _ in offline.CYCLE_COLUMNS)
    assert tuple(passes.schema.names) == tuple(c for c, _ in offline.PASS_COLUMNS)
    assert [f for f, _, _ in offline.FRICTION_COLUMNS] == list(FRICTION_FIELD_NAMES)
    units = {f.name: (f.metadata or {}).get(b'unit', b'').decode() for f in cycles.schema}
    assert units['fx_n'] == 'N' and units['mz_nm'] == 'N m' and units['stamp_ns'] == 'ns'
    assert units['slip_angle_rad'] == 'rad' and units['sliding_velocity_mps'] == 'm/s'
    assert units['flash_temperature_k'] == 'K' and units['true_fz_n'] == 'N'
    for name, unit in offline.CYCLE_COLUMNS:
        suffix = {'_n': 'N', '_nm': 'N m', '_rad': 'rad', '_mps': 'm/s', '_k': 'K',
                  '_n2': 'N^2', '_ns': 'ns', '_s': 's'}
        for end, expected in suffix.items():
            if name.endswith(end):
                assert unit == expected, name
    meta = cycles.schema.metadata
    assert meta[b'rubberfric.tires'] == b'fl,fr,rl,rr'
    assert meta[b'rubberfric.params'] == str(BAG / 'params.yaml').encode()


def test_the_truth_columns_are_the_bag_ground_truth_at_the_cycle_stamps(evaluated):
    _, cycles, _ = evaluated
    truth = read_truth(BAG)
    tire = np.array(cycles['tire'].to_pylist())
    for t in TIRES:
        mine = tire == t
        stamps = cycles['stamp_ns'].to_numpy()[mine]
        has = cycles['truth'].to_numpy()[mine]
        assert stamps[has].tolist() == truth[t].stamps.tolist()
        for column, series in (('true_fx_n', truth[t].fx), ('true_fz_n', truth[t].fz),
                               ('true_mz_nm', truth[t].mz), ('true_mu', truth[t].mu),
                               ('true_slip_angle_rad', truth[t].slip_angle)):
            values = cycles[column].to_numpy()[mine]
            assert np.array_equal(values[has], series), column
            assert np.isnan(values[~has]).all(), column


def test_the_errors_equal_a_recomputation_from_the_parquet_file(tmp_path):
    out = tmp_path / 'out'
    result = _cli('evaluate', str(BAG), '--out', str(out), '--json')
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report['failed'] == [] and len(report['bags']) == 1
    bag = report['bags'][0]
    cycles = pq.read_table(out / 'cycles' / 'braking_in_turn.parquet').to_pandas()
    passes = pq.read_table(out / 'tread' / 'braking_in_turn.parquet').to_pandas()
    assert bag['files'] == [str(out / 'cycles' / 'braking_in_turn.parquet'),
                            str(out / 'tread' / 'braking_in_turn.parquet'),
                            str(out / 'summary' / 'braking_in_turn.parquet')]
    for tire in TIRES:
        c = cycles[cycles.tire == tire]
        p = passes[passes.tire == tire]
        t = c[c.truth]
        ok = t[t.status == 0]

        def rms(a, b):
            d = (a - b).dropna()
            return math.sqrt((d ** 2).mean()) if len(d) else None
        expected = {
            'fx_n': rms(ok.fx_n, ok.true_fx_n), 'fy_n': rms(ok.fy_n, ok.true_fy_n),
            'mz_nm': rms(ok.mz_nm, ok.true_mz_nm), 'fz_n': rms(t.normal_load_n, t.true_fz_n),
            'slip_ratio': rms(t.slip_ratio, t.true_slip_ratio),
            'slip_angle_rad': rms(t.slip_angle_rad, t.true_slip_angle_rad),
            'mu_estimate': rms(t.mu_estimate, t.true_mu),
            'mu_tread': rms(*(lambda s: (s.mu_tread, s.true_mu))(
                p[p.truth & (p.true_adhesion_fraction < 0.85)])),
        }
        got = bag['errors'][tire]
        assert got['cycles'] == len(c) and got['truth'] == len(t) and got['ok'] == \
            int((c.status == 0).sum()) and got['passes'] == len(p)
        for name, value in expected.items():
            if value is None:
                assert got['rms'][name] is None, name
            else:
                assert got['rms'][name] == pytest.approx(value, rel=1e-12), (tire, name)
        # A model that echoes the truth would give zeros; these are real, finite errors.
        assert 1.0 < got['rms']['fx_n'] < 1e5 and 0.0 < got['rms']['mu_tread'] < 1e3


# -- The command line -------------------------------------------------------------------------

def _cli(*args, stderr=subprocess.PIPE, env=None):
    return subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', *args], cwd=REPO_ROOT,
                          stdout=subprocess.PIPE, stderr=stderr, text=True, timeout=300,
                          env=env)


def _today(msg):
    """Return ``msg`` in today's layout: a FrictionEstimate of an older bag gains NaN fields."""
    from rubberfric_ros.bag import messages as m
    if hasattr(msg, 'mu_peak') and not all(hasattr(msg, n) for n in m.FRICTION_FIELDS):
        fields = {n: getattr(msg, n) for n in m.FRICTION_FIELDS if hasattr(msg, n)}
        return m.friction_estimate(m.stamp_ns(msg.header), msg.status, msg.header.frame_id,
                                   **fields)
    return msg


def _bag_without(tmp_path: Path, drop: str) -> Path:
    """Write a copy of the bundled bag without one topic (and its params.yaml)."""
    from rubberfric_ros.sim.bagfile import bag_topics
    topics = {k: v for k, v in bag_topics().items() if k != drop}
    out = tmp_path / f'no_{drop.strip("/").replace("/", "_")}'
    messages = ((t, s, _today(msg)) for t, s, msg in read_messages(BAG) if t != drop)
    write_bag(out, topics, messages,
              extra_files={'params.yaml': (BAG / 'params.yaml').read_text()})
    return out


def test_a_batch_with_bad_bags_finishes_the_good_ones_and_exits_1(tmp_path):
    corrupt = tmp_path / 'corrupt'
    shutil.copytree(BAG, corrupt)
    mcap = corrupt / 'braking_in_turn.mcap'
    data = mcap.read_bytes()
    mcap.write_bytes(data[: len(data) // 3])
    no_velocity = _bag_without(tmp_path, '/vehicle_velocity')
    other_joints = tmp_path / 'other_joints'
    shutil.copytree(BAGS / 'braking', other_joints)
    for params in other_joints.glob('*.yaml'):
        if params.name != 'metadata.yaml':
            params.write_text(params.read_text().replace('wheel_fl', 'left_front_wheel'))
    out = tmp_path / 'out'
    bags = [str(BAGS / 'cornering'), str(corrupt), str(no_velocity), str(other_joints),
            str(tmp_path / 'missing')]
    result = _cli('evaluate', *bags, '--out', str(out))
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert 'Traceback' not in result.stderr
    assert lines[-1] == 'rubberfric evaluate: 4 of 5 bags failed'
    bad = lines[:-1]
    assert len(bad) == 4
    for bag, why in ((corrupt, ''), (no_velocity, 'no /vehicle_velocity topic'),
                     (other_joints, "'left_front_wheel' (tire fl) not in /wheel_speed"),
                     (tmp_path / 'missing', 'no such bag')):
        line = [x for x in bad if x.startswith(f'rubberfric evaluate: {bag}:')]
        assert len(line) == 1 and why in line[0], (bag, bad)
    written = sorted(str(p.relative_to(out)) for p in out.rglob('*') if p.is_file())
    assert written == ['cycles/cornering.parquet', 'summary/cornering.parquet',
                       'tread/cornering.parquet']
    assert pq.read_table(out / 'cycles' / 'cornering.parquet').num_rows == 4 * 3001
    assert 'cornering' in result.stdout and 'Fx [N]' in result.stdout


def test_a_folder_of_bags_and_clashing_names(tmp_path):
    fleet = tmp_path / 'fleet'
    for car in ('car1', 'car2'):
        shutil.copytree(BAGS / 'braking', fleet / car / 'drive')
    jobs = plan([str(fleet)])
    assert [j.name for j in jobs] == ['car1__drive', 'car2__drive']
    assert all(j.setup is not None and not j.error for j in jobs)
    assert plan([str(tmp_path / 'nothing_here')])[0].error.endswith('no such bag')
    (tmp_path / 'empty').mkdir()
    assert 'no bags in it' in plan([str(tmp_path / 'empty')])[0].error


def _main(capfd, *args) -> tuple[int, str]:
    """Run the command line in this process (as the console script does); (code, stderr)."""
    from rubberfric_ros.cli import main
    try:
        code = main(list(args))
    except SystemExit as exit_:
        code = exit_.code
    return code, capfd.readouterr().err


def test_user_mistakes_are_one_line_and_exit_2(tmp_path, capfd):
    for args in (['--params', str(tmp_path / 'none.yaml')], ['--workers', '2'],
                 ['--engine', 'dask', '--workers', '0'],
                 ['--engine', 'dask', '--scheduler', 'tcp://127.0.0.1:1', '--workers', '2']):
        code, err = _main(capfd, 'evaluate', str(BAG), '--out', str(tmp_path / 'o'), *args)
        assert code == 2, (args, err)
        assert len(err.strip().splitlines()) == 1 and 'Traceback' not in err, (args, err)
    # And once through a process of its own: exit code and stderr as a shell sees them.
    result = _cli('evaluate', str(BAG), '--out', str(tmp_path / 'o'), '--workers', '2')
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1, \
        result.stderr
    bad = tmp_path / 'bad.yaml'
    bad.write_text('/estimator:\n  ros__parameters:\n    tires: [fl]\n    fl: {nope: 1}\n')
    result = _cli('evaluate', str(BAG), '--params', str(bad), '--out', str(tmp_path / 'o'))
    assert result.returncode == 1
    assert "unknown estimator parameter 'fl.nope'" in result.stderr


def test_the_progress_bar_only_appears_on_a_terminal(tmp_path, capfd):
    # Not a terminal: pytest's captured stderr.
    assert _main(capfd, 'evaluate', str(BAG), '--out', str(tmp_path / 'a')) == (0, '')
    master, slave = pty.openpty()
    # A terminal of 24 x 80 (a fresh pty has 0 columns, where tqdm draws nothing).
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack('HHHH', 24, 80, 0, 0))
    try:
        process = subprocess.Popen([sys.executable, '-m', 'rubberfric_ros.cli', 'evaluate',
                                    str(BAG), '--out', str(tmp_path / 'b')], cwd=REPO_ROOT,
                                   stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        seen = b''
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk
        assert process.wait(timeout=300) == 0
    finally:
        os.close(master)
    assert b's/s]' in seen and b'100%' in seen, seen[-300:]


def test_the_node_does_not_import_the_offline_dependencies():
    code = ('import sys, rubberfric_ros.node.estimator_node, rubberfric_ros.node.readers; '
            'print(",".join(sorted(m for m in ("dask", "distributed", "pyarrow", "tqdm", '
            '"pandas") if m in sys.modules)))')
    result = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                            cwd=REPO_ROOT, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == ''


def test_the_readme_pandas_example_runs_on_evaluate_output(tmp_path):
    text = (REPO_ROOT / 'README.md').read_text(encoding='utf-8')
    section = text[text.index('## Many drives'):]
    start = section.index('```python\n') + len('```python\n')
    code = section[start:section.index('```', start)]
    result = _cli('evaluate', str(BAGS / 'braking'), str(BAGS / 'cornering'),
                  '--out', str(tmp_path / 'results'))
    assert result.returncode == 0, result.stderr
    run = subprocess.run([sys.executable, '-c', code], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.strip().splitlines()
    assert lines[0].split() == ['tire', *TIRES]
    assert [line.split()[0] for line in lines[2:]] == ['braking', 'cornering']


def test_tires_without_their_topics_are_noted_and_still_estimated(tmp_path):
    params = tmp_path / 'two.yaml'
    params.write_text('/estimator:\n  ros__parameters:\n    tires: [front_left, rear_left]\n'
                      '    effective_radius: 0.4064\n'
                      '    front_left: {wheel_joint: wheel_fl, steering_joint: steer_fl}\n'
                      '    rear_left: {wheel_joint: wheel_rl}\n')
    run = offline.evaluate_bag(BAGS / 'braking', vehicle_setup(params), io.BytesIO(),
                               io.BytesIO())
    assert run.tires == ('front_left', 'rear_left') and run.cycles == 2 * 3001
    assert 'no /front_left/tread_deformation in the bag (tire front_left: no tread passes)' \
        in run.notes
    assert len(run.notes) == 6 and run.passes == 0
    assert run.errors['rear_left']['truth'] == 0 and run.errors['rear_left']['ok'] == 3001


def test_small_row_groups_and_forgotten_truth_give_the_same_rows(monkeypatch, evaluated):
    # Rows are written in groups as the bag is read, and ground truth no pending row can need
    # is forgotten: with groups of 1000 rows and a 50 ms margin the tables must not change.
    _, cycles, passes = evaluated
    monkeypatch.setattr(offline, 'ROW_GROUP', 1000)
    monkeypatch.setattr(offline, '_TRUTH_MARGIN', 50_000_000)
    small_cycles, small_passes = io.BytesIO(), io.BytesIO()
    offline.evaluate_bag(BAG, vehicle_setup(BAG / 'params.yaml'), small_cycles, small_passes)
    a = pq.ParquetFile(io.BytesIO(small_cycles.getvalue()))
    assert a.metadata.num_row_groups > 10
    for small, whole in ((a.read(), cycles),
                         (pq.read_table(io.BytesIO(small_passes.getvalue())), passes)):
        assert small.schema == whole.schema
        assert small.to_pandas().equals(whole.to_pandas())
