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

A cycle whose velocity (or steering angle) was extrapolated past its last sample rather than
interpolated at the stamp (``sync_wait`` 0; :mod:`.extrapolation`) carries that input's
covariance too. :func:`extrapolation_covariance` carries it to the wheel-frame velocity (the
rigid-body map and the rotation by the steering angle are linear in the body velocity, and the
steering angle turns (v_long, v_lat) by d(v_long, v_lat)/d delta = (v_lat, -v_long)), from there
to the slip ratio and angle (their derivatives, below) and to the wrench through the model's
derivatives with respect to the slip (:func:`slip_derivatives`, forward differences of the
brush model). The transient slip's share of it is the caller's (the estimator scales the
velocity's covariance by it); the friction's dependence on the sliding speed is left out
(second order next to the slip's). One implementation for one cycle (floats) and for a block
(arrays). The same map carries the slip's other measured uncertainties (``slip_variance =
measured``): the velocity offset's covariance in the wheel frame and the rolling radius's
variance as that of the circumferential speed (docs/models.md, I13).
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

__all__ = ['WrenchCovariance', 'wrench_covariance', 'wrench_covariance_block', 'AXES',
           'extrapolation_covariance', 'slip_derivatives', 'SLIP_STEP', 'FLOATS', 'ARRAYS']

# Order of the matrix rows and columns.
AXES = ('fx', 'fy', 'fz', 'mz')
# Step of the differences of the wrench in the slip ratio [-] and angle [rad]: the brush
# model's breakaway is solved to round-off, far below what this step resolves.
SLIP_STEP = 1e-6
# A speed [m/s] below which the slip's derivatives are taken as zero (0/0 there).
_STILL = 1e-6
# The slip angle's domain, as the estimator keeps it [rad].
_MAX_SLIP_ANGLE = 0.5 * math.pi - 1e-9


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
                      model_variance: float, model_variance_y=None) -> WrenchCovariance:
    """
    Return the first-order covariance of the model wrench.

    ``sensitivity`` holds dF/dFz and dF/dmu (:class:`rubberfric_ros.core.tire.brush.Sensitivity`);
    ``load_variance`` [N^2] and ``level_variance`` [-] are the filters' variances (NaN: the input
    is a parameter, taken as exact), ``model_variance`` [N^2] the force model error added to Fx
    and, unless ``model_variance_y`` [N^2] is given, to Fy.
    """
    if model_variance_y is None:
        model_variance_y = model_variance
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
        fy_fy=jy * jy * vf + ky * ky * vm + model_variance_y,
        fz_fz=vf if known_load else nan,
        mz_mz=jm * jm * vf + km * km * vm if moment else nan,
        fx_fy=jx * jy * vf + kx * ky * vm,
        fx_fz=jx * vf if known_load else nan,
        fy_fz=jy * vf if known_load else nan,
        fx_mz=jx * jm * vf + kx * km * vm if moment else nan,
        fy_mz=jy * jm * vf + ky * km * vm if moment else nan,
        fz_mz=jm * vf if known_load else nan)


def wrench_covariance_block(sensitivities, load_variance, level_variance,
                            model_variance, model_variance_y=None) -> tuple:
    """
    Return :func:`wrench_covariance`'s ten entries as arrays over a block of cycles.

    ``sensitivities`` is (fx_mu, fy_mu, mz_mu, fx_fz, fy_fz, mz_fz) of arrays
    (:func:`~rubberfric_ros.core.tire.brush.sensitivity_block`); the variances are arrays
    [N^2], [-], [N^2] with NaN where the input is a parameter. Entries in the field order of
    :class:`WrenchCovariance`.
    """
    kx, ky, km, jx, jy, jm = sensitivities
    if model_variance_y is None:
        model_variance_y = model_variance
    load_variance = np.asarray(load_variance, dtype=float)
    level_variance = np.asarray(level_variance, dtype=float)
    known_load = load_variance == load_variance
    known_level = level_variance == level_variance
    vf = np.where(known_load, load_variance, 0.0)
    vm = np.where(known_level, level_variance, 0.0)
    moment = known_load | known_level
    nan = math.nan
    return (jx * jx * vf + kx * kx * vm + model_variance,
            jy * jy * vf + ky * ky * vm + model_variance_y,
            np.where(known_load, vf, nan),
            np.where(moment, jm * jm * vf + km * km * vm, nan),
            jx * jy * vf + kx * ky * vm,
            np.where(known_load, jx * vf, nan),
            np.where(known_load, jy * vf, nan),
            np.where(moment, jx * jm * vf + kx * km * vm, nan),
            np.where(moment, jy * jm * vf + ky * km * vm, nan),
            np.where(known_load, jm * vf, nan))


class _Floats:
    """The branch and elementary functions of :func:`extrapolation_covariance` on floats."""

    @staticmethod
    def where(condition, a, b):
        return a if condition else b

    magnitude = staticmethod(abs)
    cos = staticmethod(math.cos)
    sin = staticmethod(math.sin)
    maximum = staticmethod(max)

    @staticmethod
    def sign(x):
        return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


class _Arrays:
    """The same element by element on the arrays of a block."""

    where = staticmethod(np.where)
    magnitude = staticmethod(np.abs)
    cos = staticmethod(np.cos)
    sin = staticmethod(np.sin)
    maximum = staticmethod(np.maximum)
    sign = staticmethod(np.sign)


FLOATS = _Floats()
ARRAYS = _Arrays()


def slip_derivatives(wrench, slip_ratio, slip_angle, base, ops=FLOATS) -> tuple:
    """
    Return the derivatives of (Fx, Fy, Mz) in the slip ratio and the slip angle.

    ``wrench(ratio, angle)`` returns (Fx [N], Fy [N], Mz [N m]) of the model and ``base`` its
    value at (``slip_ratio``, ``slip_angle``); floats for one cycle (``ops`` :data:`FLOATS`),
    arrays for a block (:data:`ARRAYS`). Forward differences of :data:`SLIP_STEP` (backward
    at the upper ends of the domains): two model runs, a relative error of about the step over
    the slip, ample for a variance. Returns (dFx/ds, dFy/ds, dMz/ds [N, N, N m], dFx/da,
    dFy/da, dMz/da [N/rad, N/rad, N m/rad]).
    """
    h = SLIP_STEP
    ratio = ops.where(slip_ratio + h <= 1.0, slip_ratio + h, slip_ratio - h)
    angle = ops.where(slip_angle + h <= _MAX_SLIP_ANGLE, slip_angle + h, slip_angle - h)
    ds, da = ratio - slip_ratio, angle - slip_angle
    moved_ratio, moved_angle = wrench(ratio, slip_angle), wrench(slip_ratio, angle)
    return tuple((m - b) / ds for m, b in zip(moved_ratio, base)) \
        + tuple((m - b) / da for m, b in zip(moved_angle, base))


def _zero(value) -> bool:
    """Return whether ``value`` (a float or an array) is 0 everywhere."""
    return not np.any(value) if isinstance(value, np.ndarray) else value == 0.0


def extrapolation_covariance(velocity, steering, wheel_x: float, wheel_y: float, angle,
                             v_long, v_lat, circumferential_speed, derivatives,
                             ops=FLOATS, wheel_covariance=None,
                             circumferential_variance=0.0) -> tuple:
    """
    Return the wrench covariance an uncertain slip adds (floats or arrays of a block).

    The slip's uncertain inputs: an extrapolated body velocity or steering angle, and
    ``wheel_covariance`` (P_ll, P_tt, P_lt) [m^2/s^2] of the wheel-frame velocity itself (the
    velocity offset's, None: none) and ``circumferential_variance`` [m^2/s^2] of the
    circumferential speed (the rolling radius's, omega^2 var(R_e)), each independent of the
    others.

    ``velocity`` the packed covariance of (vx, vy, yaw_rate) (vx vx [m^2/s^2], vy vy, r r
    [rad^2/s^2], vx vy, vx r, vy r; :class:`~.extrapolation.SlopeMoments`), zeros when not
    extrapolated; ``steering`` the steering angle's variance [rad^2] (0: none); ``wheel_x``,
    ``wheel_y`` [m] the wheel centre, ``angle`` [rad] the steering angle; ``v_long``,
    ``v_lat`` [m/s] the wheel-frame velocity and ``circumferential_speed`` [m/s] the wheel's,
    where the slip is taken; ``derivatives`` :func:`slip_derivatives`; ``ops`` :data:`FLOATS`
    for one cycle, :data:`ARRAYS` for a block. Returns the entries (fx fx, fy fy, mz mz, fx fy,
    fx mz, fy mz) [N^2, N^2, N^2 m^2, N^2, N^2 m, N^2 m].
    """
    cxx, cyy, crr, cxy, cxr, cyr = velocity
    c, s = ops.cos(angle), ops.sin(angle)
    # d(v_long, v_lat) / d(vx, vy, r): the rigid-body map, then the rotation by the angle.
    lx, ly, lr = c, s, s * wheel_x - c * wheel_y
    tx, ty, tr = -s, c, c * wheel_x + s * wheel_y
    # P = L C L^T of (v_long, v_lat), plus the steering angle's share.
    p_ll = (lx * lx * cxx + ly * ly * cyy + lr * lr * crr
            + 2.0 * (lx * ly * cxy + lx * lr * cxr + ly * lr * cyr))
    p_tt = (tx * tx * cxx + ty * ty * cyy + tr * tr * crr
            + 2.0 * (tx * ty * cxy + tx * tr * cxr + ty * tr * cyr))
    p_lt = (lx * tx * cxx + ly * ty * cyy + lr * tr * crr + (lx * ty + ly * tx) * cxy
            + (lx * tr + lr * tx) * cxr + (ly * tr + lr * ty) * cyr)
    p_ll = p_ll + v_lat * v_lat * steering
    p_tt = p_tt + v_long * v_long * steering
    p_lt = p_lt - v_lat * v_long * steering
    if wheel_covariance is not None:
        p_ll = p_ll + wheel_covariance[0]
        p_tt = p_tt + wheel_covariance[1]
        p_lt = p_lt + wheel_covariance[2]
    # The slip ratio (vc - v_long) / max(|v_long|, |vc|) in v_long (it has no v_lat), zero
    # where it is clipped at +-1; the slip angle atan2(-v_lat, |v_long|).
    # Below _STILL the slip is not defined (the estimator stops at min_speed long before).
    speed_long, vc = ops.magnitude(v_long), ops.magnitude(circumferential_speed)
    denominator = ops.maximum(speed_long, vc)
    moving = denominator > _STILL
    safe = ops.where(moving, denominator, 1.0)
    ratio = (circumferential_speed - v_long) / safe
    k_sl = ops.where(speed_long >= vc,
                     -ops.sign(v_long) * circumferential_speed / (safe * safe), -1.0 / safe)
    inside = (ops.magnitude(ratio) < 1.0) & moving
    k_sl = ops.where(inside, k_sl, 0.0)
    square = v_long * v_long + v_lat * v_lat
    square = ops.where(square > _STILL * _STILL, square, 1.0)
    k_al = ops.sign(v_long) * v_lat / square
    k_at = -speed_long / square
    # S = K P K^T of (slip ratio, slip angle).
    s_ss = k_sl * k_sl * p_ll
    if not _zero(circumferential_variance):
        # d ratio / d V_c: 1 / |v_long| where |v_long| >= |V_c|, else v_long sgn(V_c) / V_c^2.
        k_sc = ops.where(speed_long >= vc, 1.0 / safe,
                         v_long * ops.sign(circumferential_speed) / (safe * safe))
        k_sc = ops.where(inside, k_sc, 0.0)
        s_ss = s_ss + k_sc * k_sc * circumferential_variance
    s_aa = k_al * k_al * p_ll + 2.0 * k_al * k_at * p_lt + k_at * k_at * p_tt
    s_sa = k_sl * (k_al * p_ll + k_at * p_lt)
    # G S G^T of (Fx, Fy, Mz).
    gxs, gys, gms, gxa, gya, gma = derivatives

    def entry(a_s, a_a, b_s, b_a):
        return a_s * b_s * s_ss + a_a * b_a * s_aa + (a_s * b_a + a_a * b_s) * s_sa
    return (entry(gxs, gxa, gxs, gxa), entry(gys, gya, gys, gya), entry(gms, gma, gms, gma),
            entry(gxs, gxa, gys, gya), entry(gxs, gxa, gms, gma), entry(gys, gya, gms, gma))
