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

"""Chapter-4 figures and the Table 1 text: files written whole, folder errors, table values."""

import os
from pathlib import Path

import pytest
from rubberfric_ros import cli
from rubberfric_ros.figures import brush as figures

PNG_MAGIC = b'\x89PNG\r\n\x1a\n'
EXPECTED = {'fig_4_2_lopez_pamies_fit.png', 'fig_4_3_breakaway.png',
            'fig_4_4_stress_profile.png', 'fig_4_5_longitudinal.png', 'fig_4_7_lateral.png',
            'fig_4_8_camber.png', 'fig_linear_vs_nonlinear.png'}


def test_make_all_writes_every_png(tmp_path):
    outdir = tmp_path / 'new' / 'figs'
    paths = figures.make_all(outdir)
    assert {p.name for p in paths} == EXPECTED
    for path in paths:
        data = Path(path).read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 20000
    # No temporary files are left behind.
    assert {p.name for p in outdir.iterdir()} == EXPECTED


def test_outdir_that_is_a_file_is_an_error(tmp_path, capsys):
    target = tmp_path / 'file'
    target.write_text('x')
    assert cli.main(['figures', str(target)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'Traceback' not in err[0]


def test_unwritable_outdir_is_an_error(tmp_path):
    # A folder under a regular file cannot be created, not even by root (CI runs as root, and
    # root ignores permission bits, so a chmod-ed folder would not test anything there).
    blocker = tmp_path / 'file'
    blocker.write_text('x')
    with pytest.raises(OSError):
        figures.make_all(blocker / 'sub')
    assert blocker.read_text() == 'x'


def test_failed_write_leaves_no_partial_file(tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    def broken(self, *args, **kwargs):
        raise RuntimeError('disk full')
    monkeypatch.setattr(Figure, 'savefig', broken)
    with pytest.raises(RuntimeError):
        figures.fig_4_3_breakaway(tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_table1_text_matches_physics_md_f():
    text = figures.table1_text()
    rows = {line.split('|')[1].strip(): [c.strip() for c in line.split('|')[2:-1]]
            for line in text.splitlines() if line.startswith('| 0.')}
    assert len(rows) == 15
    assert rows['0.01'][:3] == ['0.369', '0.195', '0.133']
    assert rows['0.15'][:3] == ['1.241', '1.235', '1.132']
    assert rows['0.15'][3:] == ['0.000', '0.168', '0.445']
    assert 'ILLUSTRATIVE' in text


def test_unwritable_outdir_is_one_line_even_as_root(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(os, 'access', lambda path, mode: False)
    assert cli.main(['figures', str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'not writable' in err[0]
    assert list(tmp_path.iterdir()) == []
