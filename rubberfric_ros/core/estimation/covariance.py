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
Covariance of one cycle's model wrench (Fx, Fy, Fz, Mz), first order in its two uncertain inputs.

The brush model's wrench depends on the normal load Fz and the friction level mu, each with a
variance from its filter. To first order (the linearisation the force standard deviations of
FrictionEstimate already use, tag I8) the wrench covariance is ``J S J^T`` with the Jacobian

    J = [[dFx/dFz, dFx/dmu], [dFy/dFz, dFy/dmu], [1, 0], [dMz/dFz, dMz/dmu]]

and ``S = diag(var_Fz, var_mu)`` (load and level come from separate filters: uncorrelated). The
model's own force error ``(force_model_error Fz)^2`` is added to the Fx and Fy variances alone,
independently per axis, as in the standard deviations. Fx and Fy share both inputs, so their
covariance ``dFx/dFz dFy/dFz var_Fz + dFx/dmu dFy/dmu var_mu`` is not zero: under braking in a
turn a higher friction level raises |Fx| and |Fy| together.

NaN follows the message convention "not known": the Fz entries are NaN while the load is the
``normal_load`` parameter (no variance), the Mz entries while neither input has a variance.
The per-cycle function is numpy-free on purpose (it runs once per cycle); the block one
(:func:`wrench_covariance_block`) makes the same operations over the arrays of a block.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

__all__ = ['WrenchCovariance', 'wrench_covariance', 'wrench_covariance_block', 'AXES']

# Order of the matrix rows and columns.
AXES = ('fx', 'fy', 'fz', 'mz')


@dataclass(frozen=True)
class WrenchCovariance:
    """The symmetric 4 x 4 covariance of (Fx, Fy, Fz [N], Mz [N m]), its ten distinct entries."""

    fx_fx: float   # [N^2]
    fy_fy: float   # [N^2]
    fz_fz: float   # [N^2]
    mz_mz: float   # [N^2 m^2]
    fx_fy: float   # [N^2]
    fx_fz: float   # [N^2]
    fy_fz: float   # [N^2]
    fx_mz: float   # [N^2 m]
    fy_mz: float   # [N^2 m]
    fz_mz: float   # [N^2 m]

    def matrix(self) -> tuple[tuple[float, ...], ...]:
        """Return the 4 x 4 matrix, rows and columns in :data:`AXES` order."""
        return ((self.fx_fx, self.fx_fy, self.fx_fz, self.fx_mz),
                (self.fx_fy, self.fy_fy, self.fy_fz, self.fy_mz),
                (self.fx_fz, self.fy_fz, self.fz_fz, self.fz_mz),
                (self.fx_mz, self.fy_mz, self.fz_mz, self.mz_mz))


def wrench_covariance(sensitivity, load_variance: float, level_variance: float,
                      model_variance: float) -> WrenchCovariance:
    """
    Return the first-order covariance of the model wrench.

    ``sensitivity`` holds dF/dFz and dF/dmu (:class:`rubberfric_ros.core.tire.brush.Sensitivity`);
    ``load_variance`` [N^2] and ``level_variance`` [-] are the filters' variances (NaN: the input
    is a parameter, taken as exact), ``model_variance`` [N^2] the force model error added to Fx
    and Fy.
    """
    d = sensitivity
    known_load = load_variance == load_variance
    known_level = level_variance == level_variance
    vf = load_variance if known_load else 0.0
    vm = level_variance if known_level else 0.0
    nan = math.nan
    jx, kx = d.fx_fz, d.fx_mu
    jy, ky = d.fy_fz, d.fy_mu
    jm, km = d.mz_fz, d.mz_mu
    moment = known_load or known_level
    return WrenchCovariance(
        fx_fx=jx * jx * vf + kx * kx * vm + model_variance,
        fy_fy=jy * jy * vf + ky * ky * vm + model_variance,
        fz_fz=vf if known_load else nan,
        mz_mz=jm * jm * vf + km * km * vm if moment else nan,
        fx_fy=jx * jy * vf + kx * ky * vm,
        fx_fz=jx * vf if known_load else nan,
        fy_fz=jy * vf if known_load else nan,
        fx_mz=jx * jm * vf + kx * km * vm if moment else nan,
        fy_mz=jy * jm * vf + ky * km * vm if moment else nan,
        fz_mz=jm * vf if known_load else nan)


def wrench_covariance_block(sensitivities, load_variance, level_variance,
                            model_variance) -> tuple:
    """
    Return :func:`wrench_covariance`'s ten entries as arrays over a block of cycles.

    ``sensitivities`` is (fx_mu, fy_mu, mz_mu, fx_fz, fy_fz, mz_fz) of arrays
    (:func:`~rubberfric_ros.core.tire.brush.sensitivity_block`); the variances are arrays
    [N^2], [-], [N^2] with NaN where the input is a parameter. Entries in the field order of
    :class:`WrenchCovariance`.
    """
    kx, ky, km, jx, jy, jm = sensitivities
    load_variance = np.asarray(load_variance, dtype=float)
    level_variance = np.asarray(level_variance, dtype=float)
    known_load = load_variance == load_variance
    known_level = level_variance == level_variance
    vf = np.where(known_load, load_variance, 0.0)
    vm = np.where(known_level, level_variance, 0.0)
    moment = known_load | known_level
    nan = math.nan
    return (jx * jx * vf + kx * kx * vm + model_variance,
            jy * jy * vf + ky * ky * vm + model_variance,
            np.where(known_load, vf, nan),
            np.where(moment, jm * jm * vf + km * km * vm, nan),
            jx * jy * vf + kx * ky * vm,
            np.where(known_load, jx * vf, nan),
            np.where(known_load, jy * vf, nan),
            np.where(moment, jx * jm * vf + kx * km * vm, nan),
            np.where(moment, jy * jm * vf + ky * km * vm, nan),
            np.where(known_load, jm * vf, nan))
