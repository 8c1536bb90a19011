"""
Bag I/O without ROS: bundled bags read back, schemas, byte-identical regeneration, metadata.

The bags are read with rosbags and, independently, with ``mcap`` + ``mcap-ros2-support`` with no
type registration (the schemas embedded in the MCAP file must be enough).
"""

import json
import math
import shlex
import subprocess
import sys

from conftest import REPO_ROOT
import pytest
from rubberfric_ros.bag import BagError
from rubberfric_ros.bag import messages as m
from rubberfric_ros.bag.msgdefs import MESSAGES, msg_text, SEPARATOR
from rubberfric_ros.bag.reader import bag_info, iter_raw, read_messages
from rubberfric_ros.bag.synthbag import bag_topics, NODE_NAME
from rubberfric_ros.bag.writer import BagWriter, write_bag
from rubberfric_ros.core.params import check_value, PARAMETERS_BY_NAME
from rubberfric_ros.core.synth import SCENARIOS, TIRES
import yaml

BAGS_DIR = REPO_ROOT / 'bags'
BAGS = sorted(p.name for p in BAGS_DIR.iterdir() if (p / 'metadata.yaml').is_file()) \
    if BAGS_DIR.is_dir() else []


def _mcap(name):
    return BAGS_DIR / name / f'{name}.mcap'


def test_one_bag_per_scenario_at_most_2_mb():
    """Every scenario is bundled, each bag at most 2 MB, described in bags/README.md."""
    assert set(BAGS) == set(SCENARIOS)
    readme = (BAGS_DIR / 'README.md').read_text()
    for name in BAGS:
        size = sum(f.stat().st_size for f in (BAGS_DIR / name).iterdir())
        assert size <= 2 * 1024 * 1024, (name, size)
        assert f'bags/{name}' in readme


@pytest.mark.parametrize('name', BAGS)
def test_bag_reads_back_with_rosbags(name):
    """Read with rosbags: the design's topic layout, in order, with the expected message counts."""
    info = bag_info(BAGS_DIR / name)
    assert info.topics == bag_topics()
    duration = info.parameters()['duration']
    assert info.counts['/wheel_speed'] == round(duration * 500) + 1
    assert info.counts['/vehicle_velocity'] == round(duration * 100) + 1
    assert info.counts['/steering'] == round(duration * 100) + 1
    for tire in TIRES:
        assert info.counts[f'/{tire}/ground_truth/friction'] == round(duration * 100) + 1
        # One pass per revolution: at least 4.6 per second at 12 m/s with R = 0.4064 m.
        assert info.counts[f'/{tire}/tread_deformation'] > 4 * duration
    first = next(read_messages(BAGS_DIR / name, ['/wheel_speed']))[2]
    assert list(first.name) == ['wheel_fl', 'wheel_fr', 'wheel_rl', 'wheel_rr']
    steering = next(read_messages(BAGS_DIR / name, ['/steering']))[2]
    assert list(steering.name) == ['steer_fl', 'steer_fr']


@pytest.mark.parametrize('name', BAGS)
def test_bag_decodes_with_mcap_and_no_registration(name):
    """mcap-ros2-support decodes every message from the embedded schemas alone."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    counts = {}
    with open(_mcap(name), 'rb') as handle:
        reader = make_reader(handle, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == '/fl/tread_deformation' and counts[channel.topic] == 1:
                assert len(decoded.longitudinal) == len(decoded.lateral) == 32
                assert decoded.variance > 0 and decoded.contact_length == pytest.approx(0.1)
            if channel.topic == '/rr/ground_truth/friction' and counts[channel.topic] == 1:
                assert decoded.normal_load == pytest.approx(1962.0)
    assert counts == bag_info(BAGS_DIR / name).counts


def test_embedded_schemas_equal_the_msg_text():
    """The MCAP schema of each project type starts with the .msg file verbatim."""
    from mcap.reader import make_reader
    with open(_mcap(BAGS[0]), 'rb') as handle:
        summary = make_reader(handle).get_summary()
    schemas = {s.name: s for s in summary.schemas.values()}
    for name in MESSAGES:
        schema = schemas[f'rubberfric_msgs/msg/{name}']
        assert schema.encoding == 'ros2msg'
        text = schema.data.decode()
        head = text.split(SEPARATOR + '\n')[0]
        assert head == msg_text(name)
        source = (REPO_ROOT / 'msg_defs' / 'rubberfric_msgs' / 'msg' / f'{name}.msg').read_text()
        assert head == source
        assert 'MSG: std_msgs/Header' in text


@pytest.mark.parametrize('name', BAGS)
def test_metadata_holds_scenario_seed_parameters(name):
    """custom_data carries the scenario, the seed, the command and every parameter."""
    info = bag_info(BAGS_DIR / name)
    custom = info.custom_data
    assert custom['rubberfric.scenario'] == name
    assert int(custom['rubberfric.seed']) >= 0
    assert custom['rubberfric.command'].startswith(f'rubberfric synth {name} <OUTDIR>')
    params = json.loads(custom['rubberfric.parameters'])
    assert params['scenario'] == name and params['seed'] == int(custom['rubberfric.seed'])
    assert {'material', 'tire', 'vehicle', 'sensors', 'phases'} <= set(params)
    assert params['tire']['normal_load'] > 0
    meta = yaml.safe_load((BAGS_DIR / name / 'metadata.yaml').read_text())
    info9 = meta['rosbag2_bagfile_information']
    assert info9['version'] == 9 and info9['storage_identifier'] == 'mcap'


@pytest.mark.parametrize('name', ['braking', 'cornering'])
def test_regenerating_with_the_recorded_command_gives_identical_bytes(name, tmp_path):
    """The command in a bundled bag's metadata rebuilds it byte for byte (all three files)."""
    from rubberfric_ros import cli
    command = bag_info(BAGS_DIR / name).custom_data['rubberfric.command']
    out = tmp_path / name
    argv = shlex.split(command.replace('<OUTDIR>', str(out)))
    assert argv[:2] == ['rubberfric', 'synth']
    assert cli.main(argv[1:]) == 0
    for file in (f'{name}.mcap', 'metadata.yaml', 'params.yaml'):
        assert (out / file).read_bytes() == (BAGS_DIR / name / file).read_bytes(), file
    assert sorted(p.name for p in out.iterdir()) == sorted(
        p.name for p in (BAGS_DIR / name).iterdir())


@pytest.mark.parametrize('name', BAGS)
def test_params_yaml_matches_the_node_parameters(name):
    """params.yaml addresses /<tire>/estimator with valid values of declared parameters."""
    data = yaml.safe_load((BAGS_DIR / name / 'params.yaml').read_text())
    assert set(data) == {f'/{t}/{NODE_NAME}' for t in TIRES}
    info = bag_info(BAGS_DIR / name).parameters()
    for tire in TIRES:
        params = data[f'/{tire}/{NODE_NAME}']['ros__parameters']
        flat = {}
        for key, value in params.items():
            if isinstance(value, dict):
                flat.update({f'{key}.{k}': v for k, v in value.items()})
            else:
                flat[key] = value
        for key, value in flat.items():
            spec = PARAMETERS_BY_NAME[key]
            assert type(value) is spec.kind, (key, value)
            assert check_value(spec, value) is None, key
        assert flat['wheel_joint'] == f'wheel_{tire}'
        assert flat['steering_joint'] == (f'steer_{tire}' if tire[0] == 'f' else '')
        assert flat['normal_load'] == info['tire']['normal_load']
        assert (flat['wheel_x'] > 0) == (tire[0] == 'f')
        assert (flat['wheel_y'] > 0) == (tire[1] == 'l')


def test_writer_is_atomic_and_refuses_to_overwrite(tmp_path):
    """A failed write leaves nothing; an existing bag is refused unless overwrite is asked."""
    topics = {'/a': m.JOINT_STATE}

    def broken():
        yield '/a', 1, m.joint_state(1, ['j'], velocity=[1.0])
        raise ValueError('boom')
    with pytest.raises(ValueError, match='boom'):
        write_bag(tmp_path / 'bag', topics, broken())
    assert list(tmp_path.iterdir()) == []
    good = [('/a', 5, m.joint_state(5, ['j'], velocity=[2.0]))]
    write_bag(tmp_path / 'bag', topics, good)
    with pytest.raises(BagError, match='exists'):
        write_bag(tmp_path / 'bag', topics, good)
    write_bag(tmp_path / 'bag', topics, [('/a', 7, m.joint_state(7, ['j'], velocity=[3.0]))],
              overwrite=True)
    [(_, stamp, msg)] = list(read_messages(tmp_path / 'bag'))
    assert stamp == 7 and list(msg.velocity) == [3.0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ['bag']
    with pytest.raises(ValueError, match='unregistered'):
        write_bag(tmp_path / 'other', topics, [('/b', 1, good[0][2])])


def test_writer_orders_messages_by_time_then_topic(tmp_path):
    """Messages are stored by time, ties in topic order, whatever order they came in."""
    topics = {'/first': m.JOINT_STATE, '/second': m.JOINT_STATE}
    msgs = [('/second', 2, m.joint_state(2, ['b'])), ('/first', 2, m.joint_state(2, ['a'])),
            ('/second', 1, m.joint_state(1, ['c']))]
    write_bag(tmp_path / 'bag', topics, msgs)
    assert [(t, s) for t, s, _ in read_messages(tmp_path / 'bag')] == [
        ('/second', 1), ('/first', 2), ('/second', 2)]


def test_bag_writer_removes_its_folder_on_error(tmp_path):
    """A BagWriter used as a context manager removes the partial folder when the block raises."""
    with pytest.raises(RuntimeError):
        with BagWriter(tmp_path / 'bag') as writer:
            writer.add_topic('/a', m.JOINT_STATE)
            raise RuntimeError('stop')
    assert not (tmp_path / 'bag').exists()


@pytest.mark.parametrize('make, words', [
    (lambda p: p / 'missing', 'does not exist'),
    (lambda p: (p / 'empty').mkdir() or p / 'empty', 'not a rosbag2 bag'),
])
def test_reader_errors_are_one_line(tmp_path, make, words):
    """A missing path or an empty folder is a BagError of one line."""
    with pytest.raises(BagError, match=words) as exc:
        bag_info(make(tmp_path))
    assert '\n' not in str(exc.value)


def test_corrupt_bag_is_a_bag_error(tmp_path):
    """A truncated or garbled MCAP file is a one-line BagError, at open or while reading."""
    write_bag(tmp_path / 'bag', {'/a': m.JOINT_STATE},
              [('/a', k, m.joint_state(k, ['j'], velocity=[float(k)])) for k in range(100)])
    path = tmp_path / 'bag' / 'bag.mcap'
    data = path.read_bytes()
    path.write_bytes(data[:len(data) // 2])
    with pytest.raises(BagError) as exc:
        bag_info(tmp_path / 'bag')
        list(iter_raw(tmp_path / 'bag'))
    assert '\n' not in str(exc.value)
    path.write_bytes(b'not an mcap file at all' * 10)
    with pytest.raises(BagError):
        bag_info(tmp_path / 'bag')


def _synth(*args):
    return subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', 'synth', *args],
                          capture_output=True, text=True, timeout=120, cwd=REPO_ROOT)


@pytest.mark.parametrize('args, words', [
    (['drifting', '{tmp}/x'], 'invalid choice'),
    (['braking', '{tmp}/x', '--tire', 'no_such_tire'], 'no_such_tire'),
    (['braking', '{tmp}/x', '--duration', '1'], 'duration'),
    (['braking', '{tmp}/x', '--seed', '-3'], 'seed'),
    (['braking', '/proc/rubberfric-cannot-write-here/x'], 'cannot'),
    (['braking', '{bag}'], 'exists'),
])
def test_synth_mistakes_are_one_line_exit_2(tmp_path, args, words):
    """User mistakes give exit code 2 and one stderr line, and leave no bag behind."""
    args = [a.format(tmp=tmp_path, bag=BAGS_DIR / 'braking') for a in args]
    out = _synth(*args)
    assert out.returncode == 2, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and 'Traceback' not in out.stderr, out.stderr
    assert words in lines[0]
    assert not (tmp_path / 'x').exists()


def test_synth_writes_bag_and_params(tmp_path):
    """A short synth run writes metadata, MCAP and params.yaml, and says so on stdout."""
    out = _synth('low_mu_patch', str(tmp_path / 'wet'), '--duration', '3', '--seed', '7',
                 '--wet-mu', '0.4', '--wheel-rate', '200')
    assert out.returncode == 0, out.stderr
    assert 'wet' in out.stdout
    info = bag_info(tmp_path / 'wet')
    assert info.counts['/wheel_speed'] == 601
    assert info.custom_data['rubberfric.command'] == (
        'rubberfric synth low_mu_patch <OUTDIR> --seed 7 --duration 3 --wet-mu 0.4 '
        '--wheel-rate 200')
    params = info.parameters()
    assert params['wet_mu'] == 0.4 and params['seed'] == 7
    assert (tmp_path / 'wet' / 'params.yaml').is_file()
    truth = [msg for _, _, msg in read_messages(tmp_path / 'wet', ['/rl/ground_truth/friction'])]
    assert min(msg.mu_peak for msg in truth) == pytest.approx(0.4)
    assert all(math.isnan(msg.mu_tread) for msg in truth if msg.adhesion_fraction == 1.0)
