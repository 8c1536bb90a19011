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
Bad files for the command line: one clear line on stderr, non-zero exit, nothing half-written.

Files: truncated, empty, wrong-format and corrupt MCAP bags for ``replay``;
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

import json
import math
import os
from pathlib import Path
import random
import resource
import shutil
import signal
import sqlite3
import subprocess

import pytest
from robust_helpers import assert_one_clear_line, child_env, console_script, looks_complete, \
    mcap_file, REPO_ROOT, run_script, wheel_bag
from rubberfric_ros import cli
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


# --- fit hyperelastic / fit viscoelastic: bad CSVs ----------------------------------------

TRELOAR = REPO_ROOT / 'config' / 'treloar-1944-uniaxial.csv'
DMA_HEADER = 'frequency_hz,strain_amplitude,storage_modulus_pa,loss_modulus_pa'
# More rows than any fit here should take on (the readers' limit is 100 000 rows).
HUGE_ROWS = 1_000_001


def _dma_rows() -> list[str]:
    """Return 12 consistent DMA rows from a Payne fractional SLS (4 frequencies x 3 strains)."""
    from rubberfric_ros.core.friction.viscoelastic import PayneFSLS
    material = PayneFSLS(3e6, 8e6, 1e-3, 0.5, 750.0, 0.9)
    rows = []
    for frequency in (0.1, 1.0, 10.0, 100.0):
        for strain in (0.01, 0.05, 0.1):
            omega = 2.0 * math.pi * frequency
            rows.append(f'{frequency},{strain},{float(material.storage_modulus(omega, strain))},'
                        f'{float(material.loss_modulus(omega, strain))}')
    return rows


def _garbage(n: int, seed: int) -> bytes:
    rng = random.Random(seed)
    return bytes(rng.randrange(256) for _ in range(n))


HYPER_HEADER = 'stretch,nominal_stress_mpa'
BAD_HYPER = {
    'empty file': b'',
    'blank lines only': b'\n\n   \n',
    'comments only': b'# nothing here\n# at all\n',
    'header only': f'{HYPER_HEADER}\n'.encode(),
    'one data row': f'{HYPER_HEADER}\n1.5,0.3\n'.encode(),
    'three columns': b'1.0,0.0,1\n1.5,0.3,2\n2.0,0.5,3\n3.0,1.0,4\n4.0,2.0,5\n',
    'semicolon separated': 'stretch;stress\n1.0;0\n1.5;0.3\n2;0.5\n3;1\n4;2\n'.encode(),
    'non-numeric cell': f'{HYPER_HEADER}\n1.0,0\n1.5,abc\n2,0.5\n3,1\n4,2\n'.encode(),
    'nan cell': b'1.5,nan\n2,0.5\n3,1\n4,2\n5,3\n',
    'inf cell': b'1.5,inf\n2,0.5\n3,1\n4,2\n5,3\n',
    'overflowing number 1e400': b'1.5,1e400\n2,0.5\n3,1\n4,2\n5,3\n',
    'negative stretch': b'-1.5,0.3\n2,0.5\n3,1\n4,2\n5,3\n',
    'zero stretch': b'0,0.3\n2,0.5\n3,1\n4,2\n5,3\n',
    'no stress anywhere': b'1.1,0\n1.2,0\n1.5,0\n2,0\n3,0\n',
    'stress of the wrong sign': b'1.5,-0.3\n2,-0.5\n3,-1\n4,-2\n5,-3\n',
    'huge stresses 1e300': b'1.1,1e300\n1.2,1e300\n1.5,1e301\n2,1e302\n3,1e303\n',
    'a 5 MB field': b'1.0,' + b'9' * 5_000_000 + b'\n2,0.5\n',
    'binary garbage': _garbage(4000, 1),
    'a PNG file': b'\x89PNG\r\n\x1a\n' + _garbage(500, 2),
    'latin-1 text': 'stretch,stress\n1,0\n1.5,0,3\u00e9\n'.encode('latin-1'),
}
BAD_VISCO = {
    'empty file': b'',
    'blank lines only': b'\n\n   \n',
    'comments only': b'# nothing\n',
    'header only': f'{DMA_HEADER}\n'.encode(),
    'wrong header': b'a,b,c,d\n1,2,3,4\n',
    'too few rows': ('\n'.join([DMA_HEADER] + _dma_rows()[:5]) + '\n').encode(),
    'three columns': ('\n'.join([DMA_HEADER] + ['1,0.1,1e6'] * 8) + '\n').encode(),
    'non-numeric cell': ('\n'.join([DMA_HEADER] + _dma_rows()[:6] + ['1,0.1,abc,1e5'])
                         + '\n').encode(),
    'nan cell': ('\n'.join([DMA_HEADER] + _dma_rows()[:6] + ['1,0.1,nan,1e5']) + '\n').encode(),
    'inf cell': ('\n'.join([DMA_HEADER] + _dma_rows()[:6] + ['1,inf,1e6,1e5']) + '\n').encode(),
    'negative modulus': ('\n'.join([DMA_HEADER] + _dma_rows()[:6] + ['1,0.1,-1e6,1e5'])
                         + '\n').encode(),
    'zero frequency': ('\n'.join([DMA_HEADER] + _dma_rows()[:6] + ['0,0.1,1e6,1e5'])
                       + '\n').encode(),
    'huge moduli 1e300': ('\n'.join([DMA_HEADER] + [f'{f},0.1,1e300,1e299'
                                                    for f in range(1, 8)]) + '\n').encode(),
    'a 5 MB line': (DMA_HEADER + '\n1,0.1,' + '9' * 5_000_000 + ',1\n').encode(),
    'binary garbage': _garbage(4000, 3),
    'a PNG file': b'\x89PNG\r\n\x1a\n' + _garbage(500, 4),
    'uniaxial data instead': TRELOAR.read_bytes(),
}


def _fit(capsys, kind: str, path: Path) -> tuple[int, str, str]:
    code = cli.main(['fit', kind, str(path), '--json'])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize('case', sorted(BAD_HYPER))
def test_fit_hyperelastic_refuses_bad_csv(case, tmp_path, capsys):
    """Each bad uniaxial CSV: exit 2, one stderr line that names the file, nothing on stdout."""
    path = tmp_path / 'uniaxial.csv'
    path.write_bytes(BAD_HYPER[case])
    code, out, err = _fit(capsys, 'hyperelastic', path)
    assert code == 2
    line = assert_one_clear_line(code, err, words=('rubberfric fit',))
    assert str(path) in line, line
    assert out == ''


@pytest.mark.parametrize('case', sorted(BAD_VISCO))
def test_fit_viscoelastic_refuses_bad_csv(case, tmp_path, capsys):
    """Each bad DMA CSV: exit 2, one stderr line that names the file, nothing on stdout."""
    path = tmp_path / 'dma.csv'
    path.write_bytes(BAD_VISCO[case])
    code, out, err = _fit(capsys, 'viscoelastic', path)
    assert code == 2
    line = assert_one_clear_line(code, err, words=('rubberfric fit',))
    assert str(path) in line, line
    assert out == ''


@pytest.mark.parametrize('kind', ['hyperelastic', 'viscoelastic'])
def test_fit_refuses_missing_file_and_folder(kind, tmp_path, capsys):
    """A path that does not exist, and a folder: one line naming the path."""
    for path in (tmp_path / 'absent.csv', tmp_path):
        code, out, err = _fit(capsys, kind, path)
        line = assert_one_clear_line(code, err, words=('rubberfric fit',))
        assert str(path) in line and out == ''


def _huge_csv(path: Path, kind: str) -> None:
    if kind == 'hyperelastic':
        rows = ''.join(f'{1.0 + 1e-6 * i:.7f},{0.3 * (1e-6 * i) + 1e-3:.6g}\n'
                       for i in range(HUGE_ROWS))
        path.write_text(HYPER_HEADER + '\n' + rows)
    else:
        base = _dma_rows()
        path.write_text(DMA_HEADER + '\n' + '\n'.join(base[i % 12] for i in range(HUGE_ROWS))
                        + '\n')


@pytest.mark.parametrize('kind', ['hyperelastic', 'viscoelastic'])
def test_fit_refuses_a_huge_csv(kind, tmp_path, capsys):
    """A million rows (about 20 MB): refused with the limit named, instead of fitting for ages."""
    path = tmp_path / 'huge.csv'
    _huge_csv(path, kind)
    code, out, err = _fit(capsys, kind, path)
    line = assert_one_clear_line(code, err, words=('rubberfric fit', 'rows'))
    assert str(path) in line and out == ''


@pytest.mark.parametrize('kind', ['hyperelastic', 'viscoelastic'])
def test_fit_accepts_crlf_and_bom(kind, tmp_path, capsys):
    """Spreadsheet exports (UTF-8 BOM, CRLF line ends) of good data are read, not refused."""
    text = TRELOAR.read_text() if kind == 'hyperelastic' else \
        '\n'.join([DMA_HEADER] + _dma_rows()) + '\n'
    path = tmp_path / 'export.csv'
    path.write_bytes(b'\xef\xbb\xbf' + text.replace('\n', '\r\n').encode())
    code, out, err = _fit(capsys, kind, path)
    assert code == 0, err
    result = json.loads(out)
    assert all(math.isfinite(result[k]) for k in (('mu1', 'mu2') if kind == 'hyperelastic'
                                                  else ('E0', 'E1')))


def test_fit_console_script_on_bad_csv(tmp_path):
    """The installed ``rubberfric``: exit 2, one stderr line, no traceback, empty stdout."""
    path = tmp_path / 'bad.csv'
    path.write_bytes(BAD_HYPER['non-numeric cell'])
    for kind in ('hyperelastic', 'viscoelastic'):
        done = run_script('rubberfric', ['fit', kind, path])
        assert done.returncode == 2, done
        assert_one_clear_line(done.returncode, done.stderr, words=(str(path),))
        assert done.stdout == ''


# --- synth and figures: an output folder that cannot be written ---------------------------

def _blocked(tmp_path: Path) -> Path:
    # Root ignores permission bits; nobody, root included, can create a folder under a file.
    blocker = tmp_path / 'somefile'
    blocker.write_text('a regular file, not a folder\n')
    return blocker / 'sub'


OUTPUT_COMMANDS = {
    'synth': lambda out: ['synth', 'braking', str(out), '--duration', '2'],
    'figures': lambda out: ['figures', str(out)],
}


@pytest.mark.parametrize('command', sorted(OUTPUT_COMMANDS))
def test_output_under_a_regular_file_is_one_line(command, tmp_path, capsys):
    """OUTDIR under a regular file: exit 2, one line naming the path, nothing written."""
    out = _blocked(tmp_path)
    code = cli.main(OUTPUT_COMMANDS[command](out))
    line = assert_one_clear_line(code, capsys.readouterr().err, words=(f'rubberfric {command}',))
    assert str(out.parent) in line, line
    assert looks_complete(tmp_path) == [] and not out.exists()


@pytest.mark.parametrize('command', sorted(OUTPUT_COMMANDS))
def test_output_that_is_a_regular_file_is_one_line(command, tmp_path, capsys):
    """OUTDIR is itself a regular file: refused, and the file is left as it was."""
    out = tmp_path / 'somefile'
    out.write_text('keep me\n')
    code = cli.main(OUTPUT_COMMANDS[command](out))
    assert_one_clear_line(code, capsys.readouterr().err, words=(str(out),))
    assert out.read_text() == 'keep me\n'


@pytest.mark.skipif(os.geteuid() == 0, reason='root ignores permission bits (the file trick '
                    'above covers root)')
@pytest.mark.parametrize('command', sorted(OUTPUT_COMMANDS))
def test_output_in_a_read_only_folder_is_one_line(command, tmp_path, capsys):
    """OUTDIR inside a chmod 0o500 folder (non-root runs only)."""
    parent = tmp_path / 'ro'
    parent.mkdir()
    parent.chmod(0o500)
    try:
        code = cli.main(OUTPUT_COMMANDS[command](parent / 'out'))
        assert_one_clear_line(code, capsys.readouterr().err, words=(f'rubberfric {command}',))
        assert list(parent.iterdir()) == []
    finally:
        parent.chmod(0o700)


def _limited(limit: int):
    """Return a preexec_fn that caps the size of any file the child writes (a full disk)."""
    def apply() -> None:
        # Without this the kernel kills the child with SIGXFSZ instead of failing the write.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


@pytest.mark.parametrize('command, limit', [('synth', 20_000), ('figures', 100_000)])
def test_disk_full_mid_write_leaves_nothing_that_looks_complete(command, limit, tmp_path):
    """
    The installed ``rubberfric`` with files capped at ``limit`` bytes (as a full disk).

    ``synth``'s bag outgrows the cap: no bag folder at all. ``figures``: the first figure fits,
    the second does not: what is left is complete PNGs only (each one opens), no partial one.
    """
    out = tmp_path / 'out'
    # No bytecode written under the cap: CPython writes a cut-short .pyc without an error
    # when the limit stops the write (and renames it into the shared cache, build/pycache).
    done = subprocess.run([console_script('rubberfric'), *OUTPUT_COMMANDS[command](out)],
                          capture_output=True, text=True, timeout=300,
                          env=child_env(PYTHONDONTWRITEBYTECODE='1'),
                          preexec_fn=_limited(limit), stdin=subprocess.DEVNULL)
    assert_one_clear_line(done.returncode, done.stderr, words=(f'rubberfric {command}',))
    if command == 'synth':
        assert not out.exists() and looks_complete(tmp_path) == []
    else:
        from PIL import Image
        left = looks_complete(out)
        for png in left:
            with Image.open(png) as image:
                image.load()          # a truncated PNG raises here
        assert all(p.suffix == '.png' for p in left)
        assert [p for p in out.iterdir() if p.name.startswith('.')] == []


def test_record_into_a_blocked_folder_is_one_line(tmp_path):
    """The installed ``record`` with OUTDIR under a regular file: exit 1, one line, no bag."""
    out = _blocked(tmp_path)
    done = run_script('record', [out, '/wheel_speed', '--type',
                                 '/wheel_speed=sensor_msgs/msg/JointState', '--duration', '1'])
    assert done.returncode == 1, done
    assert_one_clear_line(done.returncode, done.stderr, words=('record: error', str(out)))
    assert not out.exists()
