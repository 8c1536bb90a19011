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
Figs. 5.10-5.15: files written whole, and the drawn data checked against the equations.

The curves are read back from the figures' lines and compared with E'' and mu_H written out in
this file from Lion & Kardelky (2004) Table 1 (complex arithmetic of Eqs. 121-123, C2), and with
the reference numbers of the illustrative set; the shaded spans must be the fitted window.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from rubberfric_ros import cli
from rubberfric_ros.figures import friction as figs
from test_figures_brush import EXPECTED as BRUSH_FIGURES

PNG_SIGNATURE = b'\x89PNG\r\n\x1a\n'
LAMBDA = 0.82e-3


@pytest.fixture(scope='module')
def measured():
    return figs.setup_for('lion_kardelky_2004')


@pytest.fixture(scope='module')
def illustrative():
    return figs.setup_for('payne_illustrative')


def _lk_loss(f_hz, eps):
    w = 2 * math.pi * np.asarray(f_hz)
    z = (1j * w * 421 / (1 + 51078 * (2 / math.pi) * eps * w ** 0.449)) ** 0.494
    return (3 * 10.24e6 * z / (1 + z)).imag


def _lk_storage(f_hz, eps):
    w = 2 * math.pi * np.asarray(f_hz)
    z = (1j * w * 421 / (1 + 51078 * (2 / math.pi) * eps * w ** 0.449)) ** 0.494
    return 1.86e6 * (0.89 ** 2 + 2 / 0.89) + (3 * 10.24e6 * z / (1 + z)).real


def _lines(fig):
    ax = fig.axes[0]
    return {line.get_label(): (np.asarray(line.get_xdata()), np.asarray(line.get_ydata()))
            for line in ax.lines}


def _span(fig):
    spans = [p for p in fig.axes[0].patches if p.get_label() == figs.FITTED_LABEL]
    if not spans:
        return None
    assert len(spans) == 1
    return spans[0].get_x(), spans[0].get_x() + spans[0].get_width()


def test_make_all_writes_every_png(tmp_path, measured):
    paths = figs.make_all(tmp_path / 'figs', setup=measured)
    assert [p.name for p in paths] == list(figs.FIGURES)
    for path in paths:
        data = path.read_bytes()
        assert data.startswith(PNG_SIGNATURE) and len(data) > 20000
    # nothing half-written is left behind, and 5.16 (no data) is not faked
    assert sorted(p.name for p in (tmp_path / 'figs').iterdir()) == sorted(figs.FIGURES)
    assert not any('5_16' in name for name in figs.FIGURES)


def test_illustrative_option_has_no_fit_figure(tmp_path, illustrative):
    paths = figs.make_all(tmp_path, setup=illustrative)
    assert [p.name for p in paths] == [n for n in figs.FIGURES if '5_10' not in n]
    for name in ('fig_5_12_moduli_frequency.png', 'fig_5_13_friction_velocity.png'):
        assert _span(figs.DRAW[name](illustrative)) is None


def test_cli_figures_default_is_measured_and_option_is_illustrative(tmp_path, capsys):
    assert cli.main(['figures', str(tmp_path / 'a'), '--json']) == 0
    names = {Path(p).name for p in json.loads(capsys.readouterr().out)['figures']}
    assert 'fig_5_10_fitted_moduli.png' in names
    assert cli.main(['figures', str(tmp_path / 'b'), '--viscoelastic',
                     'payne_illustrative']) == 0
    names = {Path(p).name for p in capsys.readouterr().out.split()}
    assert 'fig_5_10_fitted_moduli.png' not in names and 'fig_5_13_friction_velocity.png' in names
    # One path a line, the brush model's figures among them.
    assert BRUSH_FIGURES <= names
    assert cli.main(['figures', str(tmp_path / 'c'), '--viscoelastic', 'nope']) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'Traceback' not in err[0]


def test_fitted_window_is_shaded(measured):
    for name in ('fig_5_10_fitted_moduli.png', 'fig_5_12_moduli_frequency.png'):
        assert _span(figs.DRAW[name](measured)) == pytest.approx((10.0, 60.0), rel=1e-12)
    assert _span(figs.draw_5_11(measured)) == pytest.approx((0.1, 5.0), rel=1e-12)   # [%]
    for draw in (figs.draw_5_13, figs.draw_5_14, figs.draw_5_15):
        # speeds whose excitation v / lambda lies in 10-60 Hz
        assert _span(draw(measured)) == pytest.approx((10 * LAMBDA, 60 * LAMBDA), rel=1e-12)


def test_moduli_curves_are_eqs_121_123(measured):
    lines = _lines(figs.draw_5_12(measured))
    for eps, label in ((0.01, '1 %'), (0.08, '8 %')):
        note = '' if eps <= 0.05 else ' (outside the fitted amplitudes)'
        f, storage = lines[f"E', {label}{note}"]
        np.testing.assert_allclose(storage, _lk_storage(f, eps) / 1e6, rtol=1e-10)
        f, loss = lines[f"E'', {label}{note}"]
        np.testing.assert_allclose(loss, _lk_loss(f, eps) / 1e6, rtol=1e-10)
    lines = _lines(figs.draw_5_11(measured))
    eps_pct, storage = lines["E' (storage)"]
    np.testing.assert_allclose(storage, _lk_storage(10.0, eps_pct / 100) / 1e6, rtol=1e-10)
    assert np.all(np.diff(storage) < 0)           # the Payne effect
    lines = _lines(figs.draw_5_10(measured))
    f, loss = lines["E'', 0.1 %"]
    assert f.min() <= 10 and f.max() >= 60
    np.testing.assert_allclose(loss, _lk_loss(f, 0.001) / 1e6, rtol=1e-10)


def test_friction_curve_is_c2_of_the_measured_compound(measured):
    lines = _lines(figs.draw_5_13(measured))
    v, mu = lines['strain amplitude 1 %']
    geometry = (math.pi / 2) * (0.2e-3 / LAMBDA) ** 3 / 0.2e6
    np.testing.assert_allclose(mu, geometry * _lk_loss(v / LAMBDA, 0.01), rtol=1e-10)
    v, mu8 = lines['strain amplitude 8 % (outside the fitted amplitudes)']
    # the numbers: 0.70 at 0.01 m/s, 0.39 at 1 m/s, 0.24 at 10 m/s
    assert [round(float(np.interp(math.log(x), np.log(v), mu8)), 2) for x in (0.01, 1, 10)] \
        == [0.70, 0.39, 0.24]


def test_heated_curves_sit_at_their_converged_temperature(measured):
    from rubberfric_ros.core.friction.hysteresis import hysteresis_friction
    temps = _lines(figs.draw_5_14(measured))
    hot = _lines(figs.draw_5_15(measured))
    for eps, label in ((0.01, '1 %'), (0.08, '8 %')):
        v, temperature = temps[f'strain amplitude {label}']
        assert np.all(temperature >= measured.temperature - 1e-9)
        _, mu_hot = hot[f'{label}, flash temperature']
        _, mu_cold = hot[f'{label}, no heating']
        mu_at_t = hysteresis_friction(measured.compound.material, figs.SURFACE, v, eps,
                                      figs.SIGMA0, temperature, measured.wlf)
        np.testing.assert_allclose(mu_hot, mu_at_t, rtol=1e-6)
        assert np.max(np.abs(mu_hot - mu_cold)) > 0.02


def test_illustrative_set_reproduces_reference_numbers(illustrative):
    v, mu = _lines(figs.draw_5_13(illustrative))['strain amplitude 8 %']
    mu_ref = np.interp(np.log([1e-4, 1.0, 10.0]), np.log(v), mu)
    np.testing.assert_allclose(mu_ref, [0.0614, 0.0894, 0.0973], rtol=3e-3)
