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
Bag I/O without ROS: bundled bags read back, schemas, regeneration (values; bytes on one CPU).

The bundled bags are the realistic world's (one per scenario); the ideal world's bags are made
into a temporary folder here, for its own regeneration check.

The bags are read with rosbags and, independently, with ``mcap`` + ``mcap-ros2-support`` with no
type registration (the schemas embedded in the MCAP file must be enough).
"""

import dataclasses
import json
import math
import shlex
import subprocess
import sys

from bag_compare import differences, yaml_differences
from conftest import flat_parameters, REPO_ROOT
import pytest
from rubberfric_ros.bag import BagError
from rubberfric_ros.bag import messages as m
from rubberfric_ros.bag.msgdefs import MESSAGES, msg_text, SEPARATOR
from rubberfric_ros.bag.reader import bag_info, iter_raw, read_messages
from rubberfric_ros.bag.writer import BagWriter, write_bag
from rubberfric_ros.core.estimation.params import check_value, PARAMETERS_BY_NAME
from rubberfric_ros.sim.bagfile import bag_topics, NODE_NAME
from rubberfric_ros.sim.common import TIRES
from rubberfric_ros.sim.realistic import BUNDLED
import yaml

BAGS_DIR = REPO_ROOT / 'bags'
BAGS = sorted(p.name for p in BAGS_DIR.iterdir() if (p / 'metadata.yaml').is_file()) \
    if BAGS_DIR.is_dir() else []


def _mcap(name):
    return BAGS_DIR / name / f'{name}.mcap'


def test_one_bag_per_scenario_at_most_2_mb():
    """Every realistic scenario is bundled, each bag at most 2 MB, described in its README."""
    assert set(BAGS) == set(BUNDLED)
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
        # One pass per revolution: over 4 per second above 8 m/s with R_e = 0.305 m.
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
                # The element reports its own measurement of the patch length.
                assert decoded.variance > 0 and 0.08 < decoded.contact_length < 0.25
            if channel.topic == '/rr/ground_truth/friction' and counts[channel.topic] == 1:
                # The rear right's static load of the default car, m g a / (2 L).
                assert decoded.normal_load == pytest.approx(1450 * 9.80665 * 1.08 / 5.4,
                                                            rel=0.01)
                assert decoded.mu_estimate == decoded.mu_peak > 0.9
    assert counts == bag_info(BAGS_DIR / name).counts


def test_embedded_schemas_equal_the_msg_text():
    """The MCAP schema of each project type starts with the .msg file verbatim."""
    from mcap.reader import make_reader
    with open(_mcap(BAGS[0]), 'rb') as handle:
        summary = make_reader(handle).get_summary()
    schemas = {s.name: s for s in summary.schemas.values()}
    # The project's messages a bag carries (the covariance and calibration outputs are not).
    for name in ('TreadDeformation', 'FrictionEstimate'):
        assert name in MESSAGES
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
    # The scenario, then only the law options that make this bag's tire differ from the default.
    command = shlex.split(custom['rubberfric.command'])
    assert command[:4] == ['rubberfric', 'synth', name, '<OUTDIR>']
    assert all(arg.startswith('--') and arg.endswith('-law') for arg in command[4::2]), command
    assert custom['rubberfric.world'] == 'realistic'
    assert custom['rubberfric.calibration'] == 'nominal'
    params = json.loads(custom['rubberfric.parameters'])
    assert params['scenario'] == name and params['seed'] == int(custom['rubberfric.seed'])
    assert {'material', 'tire', 'vehicle', 'sensors', 'road', 'phases'} <= set(params)
    assert params['world'] == 'realistic' and params['tire']['normal_load'] > 0
    truth = json.loads(custom['rubberfric.truth_calibration'])
    assert set(truth) == set(TIRES)
    for tire in TIRES:
        shares = [row['load_share'] for row in truth[tire]['load_law']]
        assert min(shares) <= 0.6 and 1.0 in shares and max(shares) >= 1.4, shares
    meta = yaml.safe_load((BAGS_DIR / name / 'metadata.yaml').read_text())
    info9 = meta['rosbag2_bagfile_information']
    assert info9['version'] == 9 and info9['storage_identifier'] == 'mcap'


@pytest.mark.parametrize('name', ['split_mu'])
def test_regenerating_with_the_recorded_command_gives_the_same_bag(name, tmp_path):
    """
    Rebuild a bundled bag with the command in its metadata: same messages, values within 1e-9.

    Not the same bytes: the bundled bag was made on another CPU, whose vectorised math may round
    the last bit differently (see bag_compare). Same-machine determinism is the next test's.
    """
    from rubberfric_ros import cli
    command = bag_info(BAGS_DIR / name).custom_data['rubberfric.command']
    out = tmp_path / name
    argv = shlex.split(command.replace('<OUTDIR>', str(out)))
    assert argv[:2] == ['rubberfric', 'synth']
    assert cli.main(argv[1:]) == 0
    assert differences(out, BAGS_DIR / name) == []
    for file in ('metadata.yaml', 'params.yaml', 'vehicle.yaml'):
        assert yaml_differences(out / file, BAGS_DIR / name / file) == [], file
    assert sorted(p.name for p in out.iterdir()) == sorted(
        p.name for p in (BAGS_DIR / name).iterdir())


SHORT_BAG = ['synth', 'split_mu', '<OUTDIR>', '--duration', '2', '--seed', '3']


@pytest.fixture(scope='module')
def short_bag(tmp_path_factory):
    """Make a 2 s realistic bag, for the determinism and comparison checks."""
    from rubberfric_ros import cli
    out = tmp_path_factory.mktemp('short') / 'split_mu'
    assert cli.main([str(out) if arg == '<OUTDIR>' else arg for arg in SHORT_BAG]) == 0
    return out


def test_the_realistic_world_is_byte_identical_on_one_machine(short_bag, tmp_path):
    """Same command, same machine: the same bytes (nothing depends on time, order or hashing)."""
    from rubberfric_ros import cli
    again = tmp_path / 'split_mu'
    assert cli.main([str(again) if arg == '<OUTDIR>' else arg for arg in SHORT_BAG]) == 0
    for file in ('split_mu.mcap', 'metadata.yaml', 'params.yaml', 'vehicle.yaml'):
        assert (again / file).read_bytes() == (short_bag / file).read_bytes(), file


def test_the_bag_comparison_sees_a_change_of_one_part_in_a_million(short_bag, tmp_path):
    """The tolerance of the regeneration test is tight enough to see a real generator change."""
    out = short_bag
    assert differences(out, out) == []
    messages = list(read_messages(out))
    index = next(i for i, item in enumerate(messages) if item[0] == '/vehicle_velocity')
    topic, stamp, first = messages[index]
    linear = dataclasses.replace(first.twist.linear, x=first.twist.linear.x * (1 + 1e-6))
    messages[index] = (topic, stamp, dataclasses.replace(
        first, twist=dataclasses.replace(first.twist, linear=linear)))
    changed = tmp_path / 'changed'
    info = bag_info(out)
    write_bag(changed, info.topics, messages, info.custom_data)
    found = differences(out, changed)
    assert len(found) == 1 and 'twist.linear.x' in found[0]
    other = tmp_path / 'other.yaml'
    other.write_text((out / 'vehicle.yaml').read_text().replace('0.3', '0.3000001', 1))
    assert yaml_differences(out / 'vehicle.yaml', other)


def test_ideal_world_regenerates_byte_for_byte_and_says_what_it_is(tmp_path):
    """The 0.1 generator, kept for self-consistency: same bytes twice, labelled ideal."""
    from rubberfric_ros import cli
    for folder in ('a', 'b'):
        assert cli.main(['synth', 'cornering', str(tmp_path / folder / 'cornering'), '--world',
                         'ideal', '--duration', '2']) == 0
    for file in ('cornering.mcap', 'metadata.yaml', 'params.yaml', 'vehicle.yaml'):
        assert (tmp_path / 'a' / 'cornering' / file).read_bytes() == \
            (tmp_path / 'b' / 'cornering' / file).read_bytes(), file
    info = bag_info(tmp_path / 'a' / 'cornering')
    assert info.custom_data['rubberfric.world'].startswith('ideal (self-consistency only')
    assert info.custom_data['rubberfric.command'] == (
        'rubberfric synth cornering <OUTDIR> --world ideal --duration 2')
    assert 'IDEAL WORLD' in (tmp_path / 'a' / 'cornering' / 'params.yaml').read_text()


@pytest.mark.parametrize('name', BAGS)
def test_params_yaml_matches_the_node_parameters(name):
    """params.yaml addresses /<tire>/estimator with valid declared parameters, calibration only."""
    data = yaml.safe_load((BAGS_DIR / name / 'params.yaml').read_text())
    assert set(data) == {f'/{t}/{NODE_NAME}' for t in TIRES}
    info = bag_info(BAGS_DIR / name).parameters()
    truth = json.loads(bag_info(BAGS_DIR / name).custom_data['rubberfric.truth_calibration'])
    for tire in TIRES:
        flat = flat_parameters(data[f'/{tire}/{NODE_NAME}']['ros__parameters'])
        for key, value in flat.items():
            spec = PARAMETERS_BY_NAME[key]
            assert type(value) is spec.kind, (key, value)
            assert check_value(spec, value) is None, key
        assert flat['wheel_joint'] == f'wheel_{tire}'
        assert flat['steering_joint'] == (f'steer_{tire}' if tire[0] == 'f' else '')
        assert (flat['wheel_x'] > 0) == (tire[0] == 'f')
        assert (flat['wheel_y'] > 0) == (tire[1] == 'l')
        # Only what a user of the car has (nominal calibration): never the road friction, the
        # contact length or the pressure shape; the load only as the corner weight on scales.
        assert not {'mu', 'mu_adhesion', 'contact_length', 'pressure_exponent'} & set(flat), flat
        assert flat['load_source'] == 'contact_length' and flat['mu_source'] == 'tread'
        static = info['static_loads'][tire]
        assert flat['normal_load'] == pytest.approx(static, rel=1e-12)
        assert flat['unloaded_radius'] == info['tire']['unloaded_radius']
        # The one-point calibration, by hand: the chord law at the sensor's own static contact
        # length gives the corner weight, and the world's own stiffness is not what it finds.
        row = next(r for r in truth[tire]['load_law'] if r['load_share'] == 1.0)
        r0, half = flat['unloaded_radius'], 0.5 * row['sensor_contact_length']
        chord_load = flat['vertical_stiffness'] * (r0 - math.sqrt(r0 * r0 - half * half))
        assert chord_load == pytest.approx(static, rel=1e-9)
        assert flat['vertical_stiffness'] != info['tire']['vertical_stiffness']
        assert flat['effective_radius'] == pytest.approx(truth[tire]['rolling_radius'], rel=1e-9)
        assert 0.2 < flat['relaxation_length'] < 1.0


@pytest.mark.parametrize('name', BAGS)
def test_vehicle_yaml_is_one_node_with_the_same_per_tire_values(name):
    """vehicle.yaml: node /estimator, tires [fl, fr, rl, rr], each tire's params.yaml values."""
    per_tire = yaml.safe_load((BAGS_DIR / name / 'params.yaml').read_text())
    vehicle = yaml.safe_load((BAGS_DIR / name / 'vehicle.yaml').read_text())
    assert set(vehicle) == {f'/**/{NODE_NAME}'}
    params = vehicle[f'/**/{NODE_NAME}']['ros__parameters']
    assert params['tires'] == list(TIRES)
    for tire in TIRES:
        own = per_tire[f'/{tire}/{NODE_NAME}']['ros__parameters']
        assert flat_parameters(params[tire]) == flat_parameters(own)
    assert set(params) == {'tires', 'vehicle_mass', *TIRES}
    assert params['vehicle_mass'] == bag_info(BAGS_DIR / name).parameters()['vehicle']['mass']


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
    (['braking', '{tmp}/x', '--world', 'ideal', '--tire', 'no_such_tire'], 'no_such_tire'),
    (['braking', '{tmp}/x', '--tire', 'table1'], '--tire applies to --world ideal only'),
    (['braking', '{tmp}/x', '--normal-load', '3000'], '--normal-load applies to --world ideal'),
    (['braking', '{tmp}/x', '--world', 'ideal', '--mass', '1200'], '--mass applies to --world'),
    (['slalom', '{tmp}/x', '--world', 'ideal'], 'needs --world realistic'),
    (['braking', '{tmp}/x', '--world', 'mars'], 'invalid choice'),
    (['braking', '{tmp}/x', '--pressure-exponent', '0.5'], 'pressure_exponent'),
    (['braking', '{tmp}/x', '--mass', '-4'], 'mass'),
    (['braking', '{tmp}/x', '--tread-correlation', '1'], 'tread_correlation'),
    (['braking', '{tmp}/x', '--duration', '1'], 'duration'),
    (['braking', '{tmp}/x', '--seed', '-3'], 'seed'),
    (['braking', '/proc/rubberfric-cannot-write-here/x'], 'cannot'),
    (['braking', '{bag}'], 'exists'),
])
def test_synth_mistakes_are_one_line_exit_2(tmp_path, capfd, args, words):
    """
    User mistakes give exit code 2 and one stderr line, and leave no bag behind.

    In the test process (``main`` as the console script calls it, argparse's exit included):
    a new interpreter per case would cost more than the cases; the process boundary itself is
    covered by test_a_synth_mistake_in_its_own_process_is_one_line.
    """
    from rubberfric_ros.cli import main
    args = [a.format(tmp=tmp_path, bag=BAGS_DIR / 'braking') for a in args]
    try:
        code = main(['synth', *args])
    except SystemExit as exit_:
        code = exit_.code
    err = capfd.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and 'Traceback' not in err, err
    assert words in lines[0]
    assert not (tmp_path / 'x').exists()


def test_a_synth_mistake_in_its_own_process_is_one_line(tmp_path):
    """The installed command: exit code 2, one line on stderr, no traceback, no bag."""
    for args, words in ((['drifting', str(tmp_path / 'x')], 'invalid choice'),
                        (['braking', str(tmp_path / 'x'), '--mass', '-4'], 'mass')):
        out = _synth(*args)
        assert out.returncode == 2, out.stderr
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and 'Traceback' not in out.stderr, out.stderr
        assert words in lines[0]
        assert not (tmp_path / 'x').exists()


def test_synth_writes_bag_and_params(tmp_path):
    """A short synth run writes metadata, MCAP and both parameter files, and says so."""
    out = _synth('low_mu_patch', str(tmp_path / 'wet'), '--duration', '3', '--seed', '7',
                 '--wet-mu', '0.4', '--wheel-rate', '200')
    assert out.returncode == 0, out.stderr
    assert 'wet' in out.stdout and 'realistic world' in out.stdout
    info = bag_info(tmp_path / 'wet')
    assert info.counts['/wheel_speed'] == 601
    assert info.custom_data['rubberfric.command'] == (
        'rubberfric synth low_mu_patch <OUTDIR> --seed 7 --duration 3 --wet-mu 0.4 '
        '--wheel-rate 200')
    params = info.parameters()
    assert params['road']['wet_mu'] == 0.4 and params['seed'] == 7
    assert (tmp_path / 'wet' / 'params.yaml').is_file()
    assert (tmp_path / 'wet' / 'vehicle.yaml').is_file()
    truth = [msg for _, _, msg in read_messages(tmp_path / 'wet', ['/rl/ground_truth/friction'])]
    # The road's texture varies the friction by about a percent around its level.
    assert min(msg.mu_peak for msg in truth) == pytest.approx(0.4, rel=0.05)
    assert all(math.isnan(msg.mu_tread) for msg in truth if msg.adhesion_fraction == 1.0)
    sliding = [msg for msg in truth if msg.adhesion_fraction < 0.9]
    assert sliding and all(0.0 < msg.mu_tread <= msg.mu_peak for msg in sliding)


def test_synth_options_reach_the_world(tmp_path):
    """Vehicle, tire and sensor options change the bag and appear in its command."""
    out = _synth('cornering', str(tmp_path / 'c'), '--duration', '2', '--mass', '1600',
                 '--pressure-exponent', '3', '--tread-gain-error', '0.02',
                 '--suspension', 'quasi_static', '--noise', '0', '--calibration', 'exact')
    assert out.returncode == 0, out.stderr
    info = bag_info(tmp_path / 'c')
    params = info.parameters()
    assert params['vehicle']['mass'] == 1600.0 and params['vehicle']['suspension'] == \
        'quasi_static'
    assert params['tire']['pressure_exponent'] == 3.0
    # --noise scales noise and biases; a gain error is asked for explicitly and stays.
    assert params['sensors']['tread_gain_error'] == 0.02
    assert params['sensors']['velocity_noise'] == 0.0 == params['sensors']['velocity_bias_x']
    assert info.custom_data['rubberfric.command'] == (
        'rubberfric synth cornering <OUTDIR> --duration 2 --mass 1600 --pressure-exponent 3 '
        '--tread-gain-error 0.02 --calibration exact --suspension quasi_static --noise 0')
    # An exact calibration hands the estimator the world's own constants.
    calibration = yaml.safe_load((tmp_path / 'c' / 'params.yaml').read_text())
    assert calibration['/fl/estimator']['ros__parameters']['pressure_exponent'] == 3.0
    assert info.custom_data['rubberfric.calibration'] == 'exact'


def test_synth_vehicle_geometry_reaches_the_calibration(tmp_path):
    """Wheelbase, CoG and track options move the wheels in both parameter files."""
    out = _synth('slalom', str(tmp_path / 's'), '--duration', '2', '--wheelbase', '2.9',
                 '--cog-to-front', '1.3', '--track', '1.5', '--roll-share-front', '0.6')
    assert out.returncode == 0, out.stderr
    params = yaml.safe_load((tmp_path / 's' / 'params.yaml').read_text())
    rear = params['/rr/estimator']['ros__parameters']
    front = params['/fl/estimator']['ros__parameters']
    assert front['wheel_x'] == 1.3 and rear['wheel_x'] == pytest.approx(-1.6)
    assert front['wheel_y'] == 0.75 and rear['wheel_y'] == -0.75
    vehicle = yaml.safe_load((tmp_path / 's' / 'vehicle.yaml').read_text())
    assert vehicle['/**/estimator']['ros__parameters']['rr']['wheel_x'] == rear['wheel_x']
    assert bag_info(tmp_path / 's').parameters()['vehicle']['roll_share_front'] == 0.6
