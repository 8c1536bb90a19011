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
The truth tire's load, radius, pressure and friction laws: forms from tire-model practice.

Each law is a plain function of numpy arrays (SI units) so that a test can check it against
values worked out by hand. None of them is the estimator's: the estimator's contact length is
the rigid-ring chord ``l = 2 sqrt(delta (2 R0 - delta))`` with ``Fz = k_z delta``, its pressure
the family ``1 - |2u - 1|^n``, its rolling radius and relaxation length constants. The chord and
the warped power family are kept here (``chord``, ``warp``) only so that ``--laws contract``
can rebuild the version 0.2 world for self-consistency checks.

MF 6.1 below is the Magic Formula / MF-Swift tyre model of Besselink, Schmeitz & Pacejka, *An
improved Magic Formula/Swift tyre model that can handle inflation pressure changes*, Vehicle
System Dynamics 48 (S1), 2010, also in Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012.
The coefficient values of the default tire are illustrative, of the size such models carry
for a passenger-car tire; none is a fit to a measured tire.

**Vertical stiffness** (progressive, the deflection part of MF 6.1's vertical model without
its speed and force terms): ``Fz = k1 delta + k2 delta^2``; ``k2 = 0`` is a linear spring.

**Contact length** ``l = 2 a`` (``a`` the half-length):

- ``swift``: ``a = R0 (q_lin delta/R0 + q_sqrt sqrt(delta/R0))``, the contact half-length of
  the MF-Swift rigid-ring model (MF 6.1; the square-root and linear terms ``Q_RA1`` /
  ``Q_RA2`` of MF-Tyre/MF-Swift property files, fitted there to measured footprints). With
  ``q_lin > 0`` it grows faster with the deflection than the chord's square root.
- ``power``: ``l = l0 (Fz / Fz0)^n``, an empirical footprint law (a straight line of
  footprint length against load on log-log axes), ``l0`` the length at the nominal load
  ``Fz0``; the default ``n = 0.65`` is illustrative, chosen above the chord's 1/2 to stand for
  tires whose footprint grows faster with load than a rigid ring's.
- ``chord``: the rigid-ring chord (the estimator's law; ``--laws contract`` only).

**Effective rolling radius** ``R_e`` (``V_c = omega R_e``):

- ``mf``: ``R_e = R0 - rho0 (D atan(B rho/rho0) + F rho/rho0)``, the Magic Formula 6.1
  effective-rolling-radius law (``BREFF``, ``DREFF``, ``FREFF``), ``rho0``
  the deflection at the nominal load: nearly load-independent around the nominal load, falling
  faster under light load, as measured on radial tires.
- ``third``: ``R_e = R0 - delta / 3``, the classic rule of thumb for a radial tire's rolling
  radius (a third of the deflection).
- ``constant``: a fixed ``R_e`` (the version 0.2 world).

**Relaxation length** ``sigma(Fz)``:

- ``mf``: ``sigma = p1 R0 sin(2 atan(Fz / (p2 Fz0)))``, the Magic Formula 6.1 lateral
  relaxation length (``PTY1``, ``PTY2``): it grows with the load
  and saturates about ``p2 Fz0``. The world realises it by a carcass whose stiffness follows
  the load, ``k_c = C / (sigma - l / 3)``.
- ``carcass``: a constant carcass stiffness; ``sigma = C / k_c + l / 3`` follows from it.

**Pressure** along the patch (``u = xi / l`` from the leading edge):

- ``beta``: ``p ∝ u^a (1 - u)^b``, a beta-function profile (a two-exponent shape that can
  lean forward as the pressure of a rolling tire does; the exponents are illustrative), with
  ``a + b`` fixed and ``a < b`` as the centroid moves forward by ``e``:
  ``a = S (1/2 - e/l) - 1``, ``b = S (1/2 + e/l) - 1``, ``S = 2 (m + 1)``, so the mean of
  ``u`` is ``1/2 - e/l`` exactly. The forward shift is the rolling-resistance arm
  ``e = f_r(V) R_l`` (the moment ``Fz e`` that resists rolling) with ``f_r(V) = f0 (1 + V /
  V_r)``, the speed law of Gillespie, *Fundamentals of Vehicle Dynamics*, ch. 10 (``f0 =
  0.01``, ``V_r`` = 100 mph, here 160 km/h), and ``R_l = R0 - delta`` the loaded radius: the
  peak moves forward as speed rises.
- ``warp``: ``1 - |2 u^gamma - 1|^n`` (the version 0.2 world's; the contract's family warped).

**Sliding friction** ``mu_k(v_s) = mu_s g(v_s)`` (``mu_s`` the road's static friction, ``v_s``
the sliding speed):

- ``stribeck``: ``g = (1 - c) + c exp(-(v_s / v_S)^alpha)``, the Stribeck curve of the LuGre
  tire models (Canudas de Wit, Tsiotras, Velenis, Basset & Gissinger, *Dynamic friction models
  for road/tire longitudinal interaction*, Vehicle System Dynamics 39(3), 2003, ``alpha = 1/2``)
  and of the friction survey of Armstrong-Helouvry, Dupont & Canudas de Wit (Automatica
  30(7), 1994; ``alpha`` 1/2 to 2); the friction at a locked
  wheel falls to a share of the peak as in Burckhardt's measured mu-slip curves (Kiencke &
  Nielsen, *Automotive Control Systems*, 2nd ed.: about 0.6-0.75 on dry asphalt).
- ``linear``: ``g = max(1 - c v_s / v_S, 1 - c)``, Dugoff's friction falling linearly with
  the sliding speed (Dugoff, Fancher & Segel, SAE 700377, 1970), floored.
- ``exponential``: ``g = 1 - c (1 - exp(-v_s / v_S))`` (the version 0.2 world's; the
  Stribeck form with ``alpha = 1``).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

__all__ = ['CONTACT_LAWS', 'PRESSURE_LAWS', 'FRICTION_LAWS', 'RADIUS_LAWS', 'RELAXATION_LAWS',
           'deflection', 'load_of_deflection', 'half_length_swift', 'deflection_swift',
           'chord_length', 'power_length', 'rolling_radius_mf', 'relaxation_mf',
           'rolling_resistance_arm', 'beta_exponents', 'beta_shape', 'friction_factor',
           'check_law']

CONTACT_LAWS = ('swift', 'power', 'chord')
PRESSURE_LAWS = ('beta', 'warp')
FRICTION_LAWS = ('stribeck', 'linear', 'exponential')
RADIUS_LAWS = ('mf', 'third', 'constant')
RELAXATION_LAWS = ('mf', 'carcass')


def deflection(fz, k1: float, k2: float) -> np.ndarray:
    """Return the deflection delta [m] at load Fz [N] of ``Fz = k1 delta + k2 delta^2``."""
    fz = np.asarray(fz, dtype=float)
    if k2 == 0.0:
        return fz / k1
    # The root of the quadratic written so that it stays accurate as k2 -> 0.
    return 2.0 * fz / (k1 + np.sqrt(k1 * k1 + 4.0 * k2 * fz))


def load_of_deflection(delta, k1: float, k2: float) -> np.ndarray:
    """Return the load [N] at deflection ``delta`` [m]: ``k1 delta + k2 delta^2``."""
    delta = np.asarray(delta, dtype=float)
    return k1 * delta + k2 * delta * delta


def half_length_swift(delta, r0: float, q_sqrt: float, q_lin: float) -> np.ndarray:
    """Return MF-Swift's half-length ``a = R0 (q_lin delta/R0 + q_sqrt sqrt(delta/R0))`` [m]."""
    x = np.asarray(delta, dtype=float) / r0
    return r0 * (q_lin * x + q_sqrt * np.sqrt(x))


def deflection_swift(half, r0: float, q_sqrt: float, q_lin: float) -> np.ndarray:
    """Return the deflection [m] whose MF-Swift half-length is ``half`` [m] (the inverse)."""
    h = np.asarray(half, dtype=float) / r0
    if q_lin == 0.0:
        y = h / q_sqrt
    else:
        # q_lin y^2 + q_sqrt y - h = 0 in y = sqrt(delta / R0), the positive root.
        y = 2.0 * h / (q_sqrt + np.sqrt(q_sqrt * q_sqrt + 4.0 * q_lin * h))
    return r0 * y * y


def chord_length(delta, r0: float) -> np.ndarray:
    """Return the rigid-ring chord ``2 sqrt(delta (2 R0 - delta))`` [m] (the estimator's law)."""
    delta = np.asarray(delta, dtype=float)
    return 2.0 * np.sqrt(delta * (2.0 * r0 - delta))


def power_length(fz, l0: float, fz0: float, exponent: float) -> np.ndarray:
    """Return the footprint power law ``l0 (Fz / Fz0)^n`` [m]."""
    return l0 * (np.asarray(fz, dtype=float) / fz0) ** exponent


def rolling_radius_mf(delta, r0: float, rho0: float, b: float, d: float, f: float) -> np.ndarray:
    """Return MF 6.1's ``R_e = R0 - rho0 (D atan(B rho/rho0) + F rho/rho0)`` [m]."""
    x = np.asarray(delta, dtype=float) / rho0
    return r0 - rho0 * (d * np.arctan(b * x) + f * x)


def relaxation_mf(fz, r0: float, fz0: float, p1: float, p2: float) -> np.ndarray:
    """Return MF 6.1's relaxation length ``p1 R0 sin(2 atan(Fz / (p2 Fz0)))`` [m]."""
    return p1 * r0 * np.sin(2.0 * np.arctan(np.asarray(fz, dtype=float) / (p2 * fz0)))


def rolling_resistance_arm(speed, loaded_radius, f0: float, speed_ref: float) -> np.ndarray:
    """Return the pressure centroid's lead ``e = f0 (1 + |V| / V_r) R_l`` [m]."""
    return f0 * (1.0 + np.abs(np.asarray(speed, dtype=float)) / speed_ref) \
        * np.asarray(loaded_radius, dtype=float)


def beta_exponents(edge: float, shift) -> tuple[np.ndarray, np.ndarray]:
    """
    Return ``(a, b)`` of the beta profile with ``a = b = edge`` at rest, centroid ``shift`` [l].

    ``S = a + b + 2`` is kept, so the shape's flatness stays and only its lean changes; the
    mean of ``u`` under ``u^a (1 - u)^b`` is ``(a + 1) / S = 1/2 - shift``.
    """
    total = 2.0 * (edge + 1.0)
    shift = np.asarray(shift, dtype=float)
    return total * (0.5 - shift) - 1.0, total * (0.5 + shift) - 1.0


def beta_shape(u, a, b, logs: Optional[tuple] = None) -> np.ndarray:
    """
    Return ``u^a (1 - u)^b`` on ``u`` in (0, 1) (rows of ``a``, ``b`` broadcast).

    ``logs``: ``(log u, log(1 - u))`` when the caller keeps them (the same ``u`` every step).
    """
    u = np.asarray(u, dtype=float)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    log_u, log_v = (np.log(u), np.log1p(-u)) if logs is None else logs
    return np.exp(a[..., None] * log_u + b[..., None] * log_v)


def friction_factor(law: str, speed, decay: float, decay_speed: float,
                    exponent: float = 1.0) -> np.ndarray:
    """Return ``g(v_s) = mu_k / mu_s`` of friction law ``law`` at sliding speed [m/s]."""
    v = np.abs(np.asarray(speed, dtype=float)) / decay_speed
    if law == 'stribeck':
        return (1.0 - decay) + decay * np.exp(-v ** exponent)
    if law == 'linear':
        return np.maximum(1.0 - decay * v, 1.0 - decay)
    if law == 'exponential':
        return 1.0 - decay * (1.0 - np.exp(-v))
    raise ValueError(f'friction law must be one of {", ".join(FRICTION_LAWS)}, got {law!r}')


def check_law(name: str, value: str, known: tuple) -> None:
    """Raise ValueError naming the field unless ``value`` is one of ``known``."""
    if value not in known:
        raise ValueError(f'{name} must be one of {", ".join(known)}, got {value!r}')
