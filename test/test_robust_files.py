"""
Bad files for the command line: one clear line on stderr, non-zero exit, nothing half-written.

Covers issue 6 (Files): truncated, empty, wrong-format and corrupt MCAP bags for ``replay``;
malformed, empty, non-numeric and huge CSVs for ``rubberfric fit hyperelastic`` and
``rubberfric fit viscoelastic``; an unwritable output folder for ``rubberfric synth`` and
``rubberfric figures``. The bulk runs the entry points in-process (``replay.main``,
``rubberfric_ros.cli.main``); a few cases run the installed console scripts as subprocesses to
show the same behaviour end to end (exit code, stderr, no traceback).

"Unwritable": the tests run as root in CI, and root ignores permission bits, so the output
folder is put *under a regular file* (``somefile/sub``), which no user can create. A
``chmod 0o500`` folder is tried as well when not running as root.
"""

from __future__ import annotations

from pathlib import Path
import random
import shutil
import sqlite3

import pytest
from robust_helpers import assert_one_clear_line, mcap_file, run_script, wheel_bag
from rubberfric_ros.bag import BagError, replay

# Fuzz sizes. Each corrupted bag costs about 10 ms to load, so 300 + 200 stay near 5 s.
CORRUPTIONS = 300
TRUNCATIONS = 200


@pytest.fixture(scope='module')
def good_bag(tmp_path_factory) -> Path:
    """Return a small valid bag (50 wheel-speed, velocity and steering messages)."""
    return wheel_bag(tmp_path_factory.mktemp('good') / 'good', count=50)


def _replay(capsys, path: Path) -> tuple[int, str]:
    # --wait-timeout 0: a bad bag must be refused before any waiting for subscribers.
    code = replay.main([str(path), '--wait-timeout', '0', '--quiet'])
    return code, capsys.readouterr().err


def _copy(good: Path, where: Path) -> tuple[Path, Path]:
    bag = where / 'bag'
    shutil.copytree(good, bag)
    return bag, mcap_file(bag)


# --- replay: bags that are not bags -------------------------------------------------------

def _missing(bag, mcap):
    shutil.rmtree(bag)


def _empty_folder(bag, mcap):
    shutil.rmtree(bag)
    bag.mkdir()


def _empty_mcap(bag, mcap):
    mcap.write_bytes(b'')


def _text_as_mcap(bag, mcap):
    mcap.write_text('time,wheel_speed\n0,1\n')


def _sqlite_as_mcap(bag, mcap):
    mcap.unlink()
    connection = sqlite3.connect(mcap)
    connection.execute('create table messages (id integer)')
    connection.commit()
    connection.close()


def _metadata_garbage(bag, mcap):
    (bag / 'metadata.yaml').write_text('{{{: : ]]')


def _metadata_wrong_schema(bag, mcap):
    (bag / 'metadata.yaml').write_text('rosbag2: 1\n')


def _metadata_empty(bag, mcap):
    (bag / 'metadata.yaml').write_text('')


def _mcap_missing(bag, mcap):
    mcap.unlink()


def _only_half_mcap(bag, mcap):
    (bag / 'metadata.yaml').unlink()
    data = mcap.read_bytes()
    mcap.write_bytes(data[:len(data) // 2])


NOT_BAGS = {
    'missing path': _missing,
    'empty folder': _empty_folder,
    'empty .mcap file': _empty_mcap,
    'text file named .mcap': _text_as_mcap,
    'sqlite file named .mcap': _sqlite_as_mcap,
    'metadata.yaml not YAML': _metadata_garbage,
    'metadata.yaml of another format': _metadata_wrong_schema,
    'metadata.yaml empty': _metadata_empty,
    'metadata but no .mcap': _mcap_missing,
    'truncated .mcap, no metadata': _only_half_mcap,
}


@pytest.mark.parametrize('case', sorted(NOT_BAGS))
def test_replay_refuses_a_broken_bag_with_one_line(case, good_bag, tmp_path, capsys):
    """Each kind of broken bag: exit 1, one stderr line naming the bag, no traceback."""
    bag, mcap = _copy(good_bag, tmp_path)
    NOT_BAGS[case](bag, mcap)
    code, err = _replay(capsys, bag)
    line = assert_one_clear_line(code, err, words=('replay: error', 'bag'))
    assert str(bag) in line


def test_replay_refuses_a_file_of_another_format(tmp_path, capsys):
    """A CSV or a PNG given as the bag: refused by its format, one line."""
    for name, data in (('data.csv', b'1,2,3\n'), ('figure.png', b'\x89PNG\r\n\x1a\n' * 8)):
        path = tmp_path / name
        path.write_bytes(data)
        code, err = _replay(capsys, path)
        assert_one_clear_line(code, err, words=(name,))


def test_replay_refuses_a_bag_without_messages(tmp_path, capsys):
    """A valid bag with topics but no messages is 'empty', not a silent success."""
    bag = wheel_bag(tmp_path / 'none', count=0)
    code, err = _replay(capsys, bag)
    assert_one_clear_line(code, err, words=('empty',))


@pytest.mark.parametrize('fraction', [0.0005, 0.01, 0.25, 0.5, 0.75, 0.99, 0.9999])
def test_replay_refuses_a_truncated_bag(fraction, good_bag, tmp_path, capsys):
    """A bag cut anywhere (a copy that stopped, a full disk) is refused before publishing."""
    bag, mcap = _copy(good_bag, tmp_path)
    data = mcap.read_bytes()
    mcap.write_bytes(data[:max(1, int(len(data) * fraction))])
    code, err = _replay(capsys, bag)
    assert_one_clear_line(code, err, words=('bag',))


def test_every_truncation_point_is_refused(good_bag, tmp_path):
    """
    TRUNCATIONS cut points drawn over the whole file: each one is a BagError of one line.

    ``load_plan`` is what ``replay`` runs before it starts ROS, so a refusal here is a refusal
    before any message goes out (never half a replay).
    """
    bag, mcap = _copy(good_bag, tmp_path)
    data = mcap.read_bytes()
    rng = random.Random(6)
    cuts = sorted(rng.sample(range(1, len(data)), TRUNCATIONS))
    refused = 0
    for cut in cuts:
        mcap.write_bytes(data[:cut])
        with pytest.raises(BagError) as error:
            replay.load_plan(str(bag))
        assert '\n' not in str(error.value) and str(error.value)
        refused += 1
    assert refused == TRUNCATIONS


def test_random_corruption_never_escapes_as_a_traceback(good_bag, tmp_path):
    """
    CORRUPTIONS bags with 1 to 64 random bytes overwritten (seeded).

    A corruption inside a message payload cannot be seen by the reader (MCAP written without
    checksums stores the CDR bytes as they are), so a load may succeed; what must never happen
    is any exception other than a one-line BagError. Both outcomes must occur, or the fuzz is
    not exercising the reader's error paths.
    """
    bag, mcap = _copy(good_bag, tmp_path)
    data = mcap.read_bytes()
    rng = random.Random(66)
    outcomes = {'refused': 0, 'loaded': 0}
    for _ in range(CORRUPTIONS):
        corrupt = bytearray(data)
        for _ in range(rng.choice((1, 2, 8, 64))):
            corrupt[rng.randrange(len(corrupt))] = rng.randrange(256)
        mcap.write_bytes(bytes(corrupt))
        try:
            plan = replay.load_plan(str(bag))
        except BagError as error:
            assert '\n' not in str(error) and str(error)
            outcomes['refused'] += 1
        else:
            assert plan.messages
            outcomes['loaded'] += 1
    assert sum(outcomes.values()) == CORRUPTIONS
    assert outcomes['refused'] > 0 and outcomes['loaded'] > 0, outcomes


def test_replay_unknown_topic_is_one_line(good_bag, capsys):
    """``--topics`` naming a topic the bag lacks: one line listing what the bag has."""
    code = replay.main([str(good_bag), '--topics', '/nope', '--wait-timeout', '0'])
    assert_one_clear_line(code, capsys.readouterr().err, words=('/nope', '/wheel_speed'))


def test_replay_console_script_on_broken_bags(good_bag, tmp_path):
    """The installed ``replay``: missing, truncated and text bags give exit 1 and one line."""
    truncated, mcap = _copy(good_bag, tmp_path)
    mcap.write_bytes(mcap.read_bytes()[:1000])
    text = tmp_path / 'notes.mcap'
    text.write_text('not a bag\n')
    for path in (tmp_path / 'absent', truncated, text):
        done = run_script('replay', [path, '--wait-timeout', '0'])
        assert done.returncode == 1, done
        assert_one_clear_line(done.returncode, done.stderr, words=('replay: error',))
        assert done.stdout == ''
