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
The world's truth tire: a discretised brush contact patch with its own numerics.

The patch of length ``l`` and width ``w`` is cut into ``N`` cells along its length (``xi`` from
the leading edge, ``u = xi / l``); each cell is one bristle (a tread block of thickness ``L0``)
whose tip either sticks to the road or slides, and whose deformation ``d = (d_x, d_y)`` [m] it
carries with it through the patch. Nothing here is the estimator's closed form or breakaway
solver; the brush physics is that of Gim & Nikravesh (IJVD 11(6), 1990) and of Pacejka, *Tire
and Vehicle Dynamics* (3rd ed.), ch. 3, integrated in time:

- **Transport.** A bristle's base rides on the belt at the circumferential speed ``V_c``, so the
  material at ``xi`` now was at ``xi - V_c dt - (l_new - l_old) / 2`` one step earlier (the patch
  is centred under the wheel, so a change of length moves both edges). Each step carries every
  cell's state along that characteristic (linear interpolation between cell centres, zero
  deformation at the leading edge): a semi-Lagrangian scheme, so every bristle keeps its own
  history of sticking and sliding.
- **Sticking.** A sticking tip stays where it is on the road while its base moves with the
  belt, so ``Dd/Dt = (V_c - V_x, -v_y) - dc/dt`` with ``(V_x, v_y)`` the wheel-centre velocity
  and ``c`` the carcass deflection (below). In steady state this is Pacejka's theoretical slip
  ``sigma = (V_c - V_x, -v_y) / V_c`` times ``xi``.
- **Stress.** The tread block is in two-dimensional simple shear ``g = d / L0`` with the
  Lopez-Pamies law (:mod:`.rubber`): ``tau = 2 W'(3 + |g|^2) g``.
- **Friction.** A sticking tip breaks away when ``|tau| > mu_s p``, ``mu_s`` the road friction
  under that cell; a sliding tip carries ``mu_k(v_s) p`` along its deformation (the radial return
  of an elastic trial step onto the friction circle) and sticks again when its trial stress falls
  below that. The sliding friction falls with the sliding speed ``v_s`` (the speed of the slip
  velocity), ``mu_k = mu_s g(v_s)`` by the tire's ``friction_law`` (:mod:`.tirelaws`: Stribeck
  by default).
- **Pressure** by the tire's ``pressure_law`` (:mod:`.tirelaws`): a beta profile
  ``u^a (1 - u)^b`` whose centroid leads the patch centre by the rolling-resistance arm
  ``e = f_r(V) R_l`` (default), or the version 0.2 world's ``1 - |2 u^gamma - 1|^n`` with
  ``gamma`` chosen so that the centroid lies ``shift V`` ahead (the forward shift of a rolling
  tire's pressure that causes its rolling resistance: Pacejka sec. 3.2, Gillespie,
  *Fundamentals of Vehicle Dynamics*, ch. 10). The cell pressures are normalised so that they
  carry exactly ``Fz``.
- **Contact length** from the load by the tire's ``contact_law`` through its progressive
  vertical spring (:mod:`.tirelaws`: MF-Swift's half-length by default, a footprint power law,
  or the rigid-ring chord of the 0.2 world).
- **Carcass.** The patch base hangs on the rim by a spring of stiffness ``k_c`` in each direction
  (the single-contact-point transient model of Pacejka, sec. 7.2; with ``relaxation_law = 'mf'``
  ``k_c`` follows the load so that the relaxation length is MF 6.1's): the base deflects by
  ``c = F / k_c``, which delays the build-up of force over a rolled distance, the relaxation
  length ``sigma ~ C / k_c + l / 3`` (``C`` the slip stiffness). Each step solves the deflection
  implicitly (one Newton step of ``F(c) = k_c c`` with the patch's 2 x 2 tangent stiffness), so
  the stiff coupling stays stable. An infinite ``k_c`` is a rigid carcass.

Forces are the cell stresses summed over the patch (midpoint rule): ``F = w dxi sum tau``, the
aligning moment ``Mz = w dxi sum (l/2 - xi) tau_y`` about the patch centre, plus the moment of
the forces about the wheel centre through the carcass deflection, ``c_x F_y - c_y F_x``.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Optional

import numpy as np

from rubberfric_ros.sim import tirelaws as laws
from rubberfric_ros.sim.rubber import ShearRubber

__all__ = ['TireSpec', 'PatchState', 'BrushPatch', 'pressure_warp']

# Largest centroid shift allowed [fraction of l]: beyond this the warp would squeeze the
# pressure into the front edge, which no rolling tire does.
_MAX_SHIFT = 0.08
# Table of the inverse shear law: nodes and the stress it must reach [Pa].
_TABLE_NODES = 4097
_TABLE_STRESS = 4.0e6


@dataclass(frozen=True)
class TireSpec:
    """
    The world's tire (SI units); defaults: a 205/55 R16 passenger-car tire, illustrative.

    The laws are those of :mod:`.tirelaws` (forms from tire-model practice, none the
    estimator's); :meth:`contract` gives the version 0.2 world's tire, whose contact length,
    pressure family and constant radius are the estimator's own (self-consistency checks only).

    Geometry: ``width`` w and ``tread_thickness`` L0 [m] of the tread; ``unloaded_radius`` R0
    [m]; ``nominal_load`` Fz0 [N], the load the MF-style laws are scaled by.
    Vertical: ``vertical_stiffness`` k1 [N/m] and ``stiffness_quadratic`` k2 [N/m^2] of
    ``Fz = k1 delta + k2 delta^2``.
    Contact length ``contact_law`` (``swift``, ``power``, ``chord``): ``contact_sqrt`` and
    ``contact_linear`` [-] the MF-Swift half-length coefficients; ``contact_exponent`` n [-] and
    ``contact_reference`` l0 [m] (the length at Fz0) of the power law.
    Rolling radius ``radius_law`` (``mf``, ``third``, ``constant``): ``radius_b``, ``radius_d``,
    ``radius_f`` [-] the MF 6.1 coefficients; ``effective_radius`` R_e [m] of ``constant``.
    Relaxation ``relaxation_law`` (``mf``, ``carcass``): ``relaxation_peak`` p1 and
    ``relaxation_peak_load`` p2 [-] of MF 6.1's law; ``carcass_stiffness`` k_c [N/m] of
    ``carcass`` (``inf`` = rigid).
    Pressure ``pressure_law`` (``beta``, ``warp``): ``pressure_edge`` m [-] the beta exponents
    at rest; ``rolling_resistance`` f0 [-] and ``resistance_speed`` V_r [m/s] of the forward
    shift ``e = f0 (1 + V/V_r) R_l``; ``pressure_exponent`` n [-] and ``pressure_shift`` [s/m]
    (contact lengths per m/s) of ``warp``.
    Friction ``friction_law`` (``stribeck``, ``linear``, ``exponential``): ``sliding_decay`` c
    [-] the share of the static friction lost at high sliding speed, ``decay_speed`` v_S
    [m/s], ``stribeck_exponent`` alpha [-].
    ``cells`` N, the number of bristles along the patch.
    """

    width: float = 0.16
    tread_thickness: float = 0.008
    unloaded_radius: float = 0.316
    nominal_load: float = 4000.0
    vertical_stiffness: float = 2.4e5
    stiffness_quadratic: float = 1.2e6
    contact_law: str = 'swift'
    contact_sqrt: float = 0.76
    contact_linear: float = 0.90
    contact_exponent: float = 0.65
    contact_reference: float = 0.135
    radius_law: str = 'mf'
    radius_b: float = 8.4
    radius_d: float = 0.26
    radius_f: float = 0.07
    effective_radius: float = 0.305
    relaxation_law: str = 'mf'
    relaxation_peak: float = 2.0
    relaxation_peak_load: float = 1.9
    carcass_stiffness: float = 4.8e5
    pressure_law: str = 'beta'
    pressure_edge: float = 0.7
    rolling_resistance: float = 0.010
    resistance_speed: float = 44.4
    pressure_exponent: float = 4.0
    pressure_shift: float = 6.0e-4
    friction_law: str = 'stribeck'
    sliding_decay: float = 0.3
    decay_speed: float = 10.0
    stribeck_exponent: float = 0.5
    cells: int = 64

    @classmethod
    def contract(cls, **changes) -> 'TireSpec':
        """Return the version 0.2 world's tire: the estimator's chord law, warp, R_e fixed."""
        base = {'vertical_stiffness': 4.0e5, 'stiffness_quadratic': 0.0, 'contact_law': 'chord',
                'radius_law': 'constant', 'relaxation_law': 'carcass', 'pressure_law': 'warp',
                'friction_law': 'exponential', 'decay_speed': 6.0}
        base.update(changes)
        return cls(**base)

    def __post_init__(self) -> None:
        checks = {
            'width': (1e-3, 2.0), 'tread_thickness': (5e-4, 0.2),
            'unloaded_radius': (0.05, 5.0), 'effective_radius': (0.05, 5.0),
            'nominal_load': (1.0, 1e6), 'vertical_stiffness': (1e3, 1e8),
            'stiffness_quadratic': (0.0, 1e10), 'contact_sqrt': (0.01, 5.0),
            'contact_linear': (0.0, 20.0), 'contact_exponent': (0.3, 1.5),
            'contact_reference': (1e-3, 2.0), 'radius_b': (0.0, 100.0),
            'radius_d': (0.0, 5.0), 'radius_f': (0.0, 5.0), 'relaxation_peak': (0.05, 20.0),
            'relaxation_peak_load': (0.1, 20.0), 'pressure_edge': (0.05, 20.0),
            'rolling_resistance': (0.0, 0.1), 'resistance_speed': (0.1, 1e4),
            'pressure_exponent': (1.0, 50.0), 'pressure_shift': (0.0, 0.01),
            'sliding_decay': (0.0, 0.9), 'decay_speed': (0.01, 1000.0),
            'stribeck_exponent': (0.1, 5.0),
        }
        for name, (low, high) in checks.items():
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value)
                    and low <= value <= high):
                raise ValueError(f'{name} must be in [{low:g}, {high:g}] (SI units), got '
                                 f'{value!r}')
        for name, known in (('contact_law', laws.CONTACT_LAWS),
                            ('radius_law', laws.RADIUS_LAWS),
                            ('relaxation_law', laws.RELAXATION_LAWS),
                            ('pressure_law', laws.PRESSURE_LAWS),
                            ('friction_law', laws.FRICTION_LAWS)):
            laws.check_law(name, getattr(self, name), known)
        if not self.carcass_stiffness > 0.0:
            raise ValueError(f'carcass_stiffness must be > 0 N/m (inf = rigid), got '
                             f'{self.carcass_stiffness!r}')
        if not (isinstance(self.cells, int) and 8 <= self.cells <= 4096):
            raise ValueError(f'cells must be an integer in [8, 4096], got {self.cells!r}')
        if self.effective_radius > self.unloaded_radius:
            raise ValueError('effective_radius must not exceed unloaded_radius')

    def deflection(self, fz) -> np.ndarray:
        """Return the vertical deflection delta [m] at load Fz [N] (progressive spring)."""
        fz = np.asarray(fz, dtype=float)
        return self._remembered('deflection', fz, self._deflection)

    def _deflection(self, fz: np.ndarray) -> np.ndarray:
        if np.any(fz < 0.0):
            raise ValueError('normal load below 0 N')
        delta = laws.deflection(fz, self.vertical_stiffness, self.stiffness_quadratic)
        if np.any(delta >= 0.5 * self.unloaded_radius):
            raise ValueError('normal load too high: the tire would bottom out')
        return delta

    def contact_length(self, fz) -> np.ndarray:
        """Return the contact length l [m] at load Fz [N] by the tire's ``contact_law``."""
        fz = np.asarray(fz, dtype=float)
        return self._remembered('contact_length', fz, self._contact_length)

    def _contact_length(self, fz: np.ndarray) -> np.ndarray:
        if self.contact_law == 'power':
            self.deflection(fz)
            return laws.power_length(fz, self.contact_reference, self.nominal_load,
                                     self.contact_exponent)
        delta = self.deflection(fz)
        if self.contact_law == 'chord':
            return laws.chord_length(delta, self.unloaded_radius)
        return 2.0 * laws.half_length_swift(delta, self.unloaded_radius, self.contact_sqrt,
                                            self.contact_linear)

    def _remembered(self, kind: str, fz: np.ndarray, compute) -> np.ndarray:
        """
        Return ``compute(fz)``, kept for the last load of each kind (read-only).

        A step of the world asks for the same loads' deflection and contact length some
        eight times (the patch, its pressure, its carcass, the rolling radius): their checks
        and laws were a tenth of a simulation. The value is the same array every time.
        """
        key = (fz.shape, fz.tobytes())
        memo = self.__dict__.setdefault('_memo', {})
        last = memo.get(kind)
        if last is not None and last[0] == key:
            return last[1]
        value = np.asarray(compute(fz))
        value.flags.writeable = False
        memo[kind] = (key, value)
        return value

    def load(self, length) -> np.ndarray:
        """Return the load [N] whose contact length is ``length`` [m] (inverse of the above)."""
        length = np.asarray(length, dtype=float)
        if self.contact_law == 'power':
            return self.nominal_load * (length / self.contact_reference) \
                ** (1.0 / self.contact_exponent)
        r0 = self.unloaded_radius
        half = 0.5 * length
        if self.contact_law == 'chord':
            delta = r0 - np.sqrt(r0 * r0 - half * half)
        else:
            delta = laws.deflection_swift(half, r0, self.contact_sqrt, self.contact_linear)
        return laws.load_of_deflection(delta, self.vertical_stiffness, self.stiffness_quadratic)

    def rolling_radius(self, fz) -> np.ndarray:
        """Return the effective rolling radius R_e [m] at load Fz [N] (``V_c = omega R_e``)."""
        fz = np.asarray(fz, dtype=float)
        if self.radius_law == 'constant':
            return np.full(fz.shape, self.effective_radius)
        delta = self.deflection(fz)
        if self.radius_law == 'third':
            return self.unloaded_radius - delta / 3.0
        rho0 = self.__dict__.get('_nominal_deflection')
        if rho0 is None:
            rho0 = self.__dict__['_nominal_deflection'] = float(
                self._deflection(np.asarray(self.nominal_load, dtype=float)))
        return laws.rolling_radius_mf(delta, self.unloaded_radius, rho0, self.radius_b,
                                      self.radius_d, self.radius_f)

    def slip_stiffness(self, rubber: ShearRubber, fz) -> np.ndarray:
        """Return the small-slip stiffness ``C = mu0 w l^2 / (2 L0)`` [N] at load Fz [N]."""
        length = self.contact_length(fz)
        return rubber.mu0 * self.width * length ** 2 / (2.0 * self.tread_thickness)

    def carcass_stiffness_at(self, rubber: ShearRubber, fz) -> np.ndarray:
        """
        Return the carcass stiffness k_c [N/m] at load Fz [N].

        ``carcass``: the constant. ``mf``: the stiffness that gives MF 6.1's relaxation length,
        ``k_c = C / (sigma - l / 3)`` (at least ``C / (l / 3)``: a carcass cannot make the
        build-up faster than the brush's own).
        """
        fz = np.asarray(fz, dtype=float)
        if self.relaxation_law == 'carcass':
            return np.full(fz.shape, self.carcass_stiffness)
        length = self.contact_length(fz)
        sigma = laws.relaxation_mf(fz, self.unloaded_radius, self.nominal_load,
                                   self.relaxation_peak, self.relaxation_peak_load)
        carcass_part = np.maximum(sigma - length / 3.0, length / 3.0)
        return self.slip_stiffness(rubber, fz) / carcass_part

    def relaxation_length(self, rubber: ShearRubber, fz) -> np.ndarray:
        """
        Return the relaxation length [m] at load Fz [N]: ``C / k_c + l / 3``.

        ``C / k_c`` is the carcass's share (Pacejka sec. 7.2); ``l / 3`` the brush's own delay,
        the area above the linear brush's force build-up ``2 s/l - (s/l)^2`` over the first
        rolled contact length ``l``. This is what a first-order fit to a slip step would find
        at small slip; with ``relaxation_law = 'mf'`` it is MF 6.1's ``sigma(Fz)``.
        """
        length = self.contact_length(fz)
        carcass = self.slip_stiffness(rubber, fz) / self.carcass_stiffness_at(rubber, fz)
        return carcass + length / 3.0

    def pressure_lead(self, fz, speed) -> np.ndarray:
        """Return the pressure centroid's lead over the patch centre [fraction of l]."""
        fz = np.asarray(fz, dtype=float)
        length = self.contact_length(fz)
        if self.pressure_law == 'warp':
            return self.pressure_shift * np.abs(np.asarray(speed, dtype=float)) \
                + 0.0 * length
        loaded = self.unloaded_radius - self.deflection(fz)
        arm = laws.rolling_resistance_arm(speed, loaded, self.rolling_resistance,
                                          self.resistance_speed)
        return np.minimum(arm / length, _MAX_SHIFT)

    def friction_factor(self, speed) -> np.ndarray:
        """Return ``mu_k / mu_s`` [-] at sliding speed [m/s] by the tire's ``friction_law``."""
        return laws.friction_factor(self.friction_law, speed, self.sliding_decay,
                                    self.decay_speed, self.stribeck_exponent)

    def law_names(self) -> dict:
        """Return the names of the tire's laws (for metadata and honesty checks)."""
        return {'contact_length': self.contact_law,
                'vertical_stiffness': 'progressive' if self.stiffness_quadratic > 0.0
                else 'linear',
                'rolling_radius': self.radius_law, 'relaxation_length': self.relaxation_law,
                'pressure': self.pressure_law, 'sliding_friction': self.friction_law}


def pressure_warp(exponent: float, shift) -> np.ndarray:
    """
    Return ``gamma`` of the warp ``u' = u^gamma`` that moves the centroid ``shift`` [l] forward.

    The centroid of ``1 - |2 u^gamma - 1|^n`` is tabulated once per exponent (trapezoid rule on
    4001 points, gamma in [0.2, 1]) and inverted by interpolation.
    """
    table = _warp_table(float(exponent))
    # A very flat pressure (large n) cannot move far: it saturates at the table's end.
    shift = np.clip(np.asarray(shift, dtype=float), 0.0, min(_MAX_SHIFT, table[0][-1]))
    return np.interp(shift, table[0], table[1])


_WARP_CACHE: dict = {}


def _warp_table(exponent: float) -> tuple[np.ndarray, np.ndarray]:
    if exponent not in _WARP_CACHE:
        u = np.linspace(0.0, 1.0, 4001)
        gammas = np.linspace(1.0, 0.2, 161)
        shifts = []
        for gamma in gammas:
            shape = 1.0 - np.abs(2.0 * u ** gamma - 1.0) ** exponent
            shifts.append(0.5 - np.trapezoid(u * shape, u) / np.trapezoid(shape, u))
        _WARP_CACHE[exponent] = (np.asarray(shifts), gammas)
    return _WARP_CACHE[exponent]


@dataclass(frozen=True)
class PatchState:
    """
    What one step gives, per tire (arrays of shape (K,), SI units).

    ``fx``, ``fy`` [N] and ``mz`` [N m] in the tire frame; ``adhesion_fraction`` the share of
    the patch that sticks; ``mu_sliding`` the stress over the pressure of the sliding cells (NaN
    where none slides); ``length`` [m]; ``carcass`` (K, 2) the base deflection [m];
    ``sliding_speed`` [m/s] the speed of the rim's slip velocity.
    """

    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    adhesion_fraction: np.ndarray
    mu_sliding: np.ndarray
    length: np.ndarray
    carcass: np.ndarray
    sliding_speed: np.ndarray


class BrushPatch:
    """
    ``count`` tires' contact patches stepped together (vectorised over tires and cells).

    Call :meth:`step` once per time step with each tire's wheel-centre velocity, spin speed,
    load and the road friction under each cell (:meth:`cell_offsets` says where the cells are).
    :attr:`deformation` (K, N, 2) [m] and :attr:`u` (N,) are the state after the last step.
    """

    def __init__(self, tire: TireSpec, rubber: ShearRubber, count: int = 4) -> None:
        """Create ``count`` unloaded patches of ``tire`` with tread rubber ``rubber``."""
        self.tire = tire
        self.rubber = rubber
        self.count = int(count)
        n = tire.cells
        self.u = (np.arange(n) + 0.5) / n
        self._lever_u = 0.5 - self.u
        self.deformation = np.zeros((self.count, n, 2))
        self.sliding = np.zeros((self.count, n), dtype=bool)
        self.carcass = np.zeros((self.count, 2))
        self.length: Optional[np.ndarray] = None
        g_hi = float(rubber.strain(_TABLE_STRESS))
        self._g_nodes = np.linspace(0.0, g_hi, _TABLE_NODES)
        self._tau_nodes = rubber.stress(self._g_nodes)
        self._log_u = np.log(self.u)
        self._logs = (self._log_u, np.log1p(-self.u))
        self._rows = (np.arange(self.count) * n)[:, None]

    def cell_offsets(self, length) -> np.ndarray:
        """Return each cell's position ahead of the wheel centre [m], shape (K, N)."""
        return np.asarray(length, dtype=float)[:, None] * self._lever_u[None, :]

    def pressure(self, fz, length, speed) -> np.ndarray:
        """Return the cell pressures [Pa], shape (K, N), carrying exactly Fz [N] each."""
        t = self.tire
        if t.pressure_law == 'warp':
            gamma = pressure_warp(t.pressure_exponent, t.pressure_shift * np.abs(speed))
            warped = np.exp(np.asarray(gamma)[:, None] * self._log_u[None, :])
            shape = 1.0 - np.abs(2.0 * warped - 1.0) ** t.pressure_exponent
        else:
            a, b = laws.beta_exponents(t.pressure_edge, t.pressure_lead(fz, speed))
            shape = laws.beta_shape(self.u, a, b, self._logs)
        area = t.width * np.asarray(length, dtype=float) / t.cells
        return shape * (np.asarray(fz, dtype=float) / (area * shape.sum(axis=1)))[:, None]

    def _strain(self, tau: np.ndarray) -> np.ndarray:
        return np.interp(tau, self._tau_nodes, self._g_nodes)

    def _return_map(self, trial, sliding, mu_static, mu_kinetic, pressure):
        """Stick where the trial stress is within the limit, else slide onto mu_k p."""
        l0 = self.tire.tread_thickness
        g = np.sqrt(trial[..., 0] ** 2 + trial[..., 1] ** 2) / l0
        secant = self.rubber.secant(g)
        limit = np.where(sliding, mu_kinetic, mu_static) * pressure
        slides = secant * g > limit
        g_slide = self._strain(mu_kinetic * pressure)
        with np.errstate(divide='ignore', invalid='ignore'):
            scale = np.where(slides & (g > 0.0), g_slide / g, 1.0)
        d = trial * scale[..., None]
        g_new = np.where(slides, g_slide, g)
        secant = np.where(slides, self.rubber.secant(g_new), secant)
        tau = d * (secant / l0)[..., None]
        return d, slides, tau, secant

    def step(self, dt: float, v_long, v_lat, v_c, fz, mu_road) -> PatchState:
        """
        Advance every patch by ``dt`` [s] and return the forces at the end of the step.

        ``v_long``, ``v_lat`` [m/s]: wheel-centre velocity in the wheel frame; ``v_c`` [m/s]:
        circumferential speed ``omega R_e`` (> 0); ``fz`` [N] the load; ``mu_road`` (K, N) the
        road friction under each cell at the end of the step (from :meth:`cell_offsets`).
        """
        t = self.tire
        n = t.cells
        v_long = np.asarray(v_long, dtype=float)
        v_lat = np.asarray(v_lat, dtype=float)
        v_c = np.asarray(v_c, dtype=float)
        fz = np.asarray(fz, dtype=float)
        length = t.contact_length(fz)
        old = length if self.length is None else self.length
        # Where each cell's material was one step ago, in cell indices of the old grid.
        advance = v_c * dt + 0.5 * (length - old)
        xi = self.u[None, :] * length[:, None]
        position = (xi - advance[:, None]) / old[:, None] * n - 0.5
        entered = position < -0.5
        lead = ~entered & (position < 0.0)
        low = np.minimum(np.maximum(np.floor(position), 0.0), n - 1).astype(np.intp)
        high = np.minimum(low + 1, n - 1)
        weight = np.minimum(np.maximum(position - low, 0.0), 1.0)[..., None]
        d = self.deformation
        flat = d.reshape(-1, 2)
        rows = self._rows
        # np.take rather than fancy indexing: the same gather, a third of the time.
        carried = np.take(flat, low + rows, axis=0) * (1.0 - weight) \
            + np.take(flat, high + rows, axis=0) * weight
        # Between the leading edge (no deformation) and the first cell centre.
        ramp = np.minimum(np.maximum(2.0 * position + 1.0, 0.0), 1.0)[..., None] * d[:, :1, :]
        carried = np.where(lead[..., None], ramp, carried)
        carried[entered] = 0.0
        nearest = np.minimum(np.maximum(np.rint(position), 0.0), n - 1).astype(np.intp)
        sliding = np.take(self.sliding.reshape(-1), nearest + rows) & ~entered
        # A bristle that entered during the step has been in contact for part of it only.
        with np.errstate(divide='ignore', invalid='ignore'):
            share = np.where(entered, np.minimum(np.maximum(xi / advance[:, None], 0.0), 1.0),
                             1.0)
        rate = np.empty((self.count, 2))
        rate[:, 0] = v_c - v_long
        rate[:, 1] = -v_lat
        speed = np.hypot(rate[:, 0], rate[:, 1])
        mu_static = np.asarray(mu_road, dtype=float)
        mu_kinetic = mu_static * t.friction_factor(speed)[:, None]
        pressure = self.pressure(fz, length, v_long)
        trial = carried + rate[:, None, :] * (dt * share)[..., None]
        area = t.width * length / n
        carcass = self.carcass
        if t.relaxation_law == 'mf' or math.isfinite(t.carcass_stiffness):
            k_c = t.carcass_stiffness_at(self.rubber, fz)
            mapped, slides, tau, secant = self._return_map(trial, sliding, mu_static,
                                                           mu_kinetic, pressure)
            force = area[:, None] * tau.sum(axis=1)
            # One Newton step of F(c) = k_c c with the patch's tangent stiffness: a sticking
            # bristle resists a base motion in every direction (its secant modulus), a sliding
            # one only across its stress (the stress turns, its size is the friction's). The
            # across-part matters: a saturated patch turned by a soft carcass would otherwise
            # overshoot and flip its force direction from step to step.
            k = (area[:, None] * secant / t.tread_thickness)
            with np.errstate(divide='ignore', invalid='ignore'):
                size = np.hypot(mapped[..., 0], mapped[..., 1])
                ex = np.where(slides & (size > 0.0), mapped[..., 0] / size, 0.0)
                ey = np.where(slides & (size > 0.0), mapped[..., 1] / size, 0.0)
            k_xx = (k * (1.0 - ex * ex)).sum(axis=1) + k_c
            k_yy = (k * (1.0 - ey * ey)).sum(axis=1) + k_c
            k_xy = -(k * ex * ey).sum(axis=1)
            residual = force - k_c[:, None] * carcass
            det = k_xx * k_yy - k_xy * k_xy
            delta = np.empty((self.count, 2))
            delta[:, 0] = (k_yy * residual[:, 0] - k_xy * residual[:, 1]) / det
            delta[:, 1] = (k_xx * residual[:, 1] - k_xy * residual[:, 0]) / det
            trial = trial - delta[:, None, :] * share[..., None]
            carcass = carcass + delta
        d, slides, tau, _ = self._return_map(trial, sliding, mu_static, mu_kinetic, pressure)
        self.deformation = d
        self.sliding = slides
        self.carcass = carcass
        self.length = length
        fx = area * tau[..., 0].sum(axis=1)
        fy = area * tau[..., 1].sum(axis=1)
        mz = area * length * (tau[..., 1] * self._lever_u[None, :]).sum(axis=1)
        mz = mz + carcass[:, 0] * fy - carcass[:, 1] * fx
        count = slides.sum(axis=1)
        stress = np.hypot(tau[..., 0], tau[..., 1])
        with np.errstate(divide='ignore', invalid='ignore'):
            mu_sliding = np.where(count > 0, np.where(slides, stress, 0.0).sum(axis=1)
                                  / np.where(slides, pressure, 0.0).sum(axis=1), math.nan)
        return PatchState(fx, fy, mz, 1.0 - count / n, mu_sliding, length, carcass.copy(),
                          speed)

    def run_steady(self, v_long, v_lat, v_c, fz, mu, steps: Optional[int] = None,
                   dt: Optional[float] = None) -> PatchState:
        """
        Return the state after rolling long enough at constant inputs to forget the start.

        ``mu`` is one road friction per tire (uniform road). By default each step advances the
        belt by one cell and the tire rolls 10 contact lengths plus 8 relaxation lengths.
        """
        fz = np.asarray(fz, dtype=float)
        v_c = np.asarray(v_c, dtype=float)
        length = self.tire.contact_length(fz)
        if dt is None:
            dt = float(np.min(length / self.tire.cells / v_c))
        if steps is None:
            relax = self.tire.relaxation_length(self.rubber, fz)
            steps = int(np.ceil(np.max((10.0 * length + 8.0 * relax) / v_c) / dt))
        mu_cells = np.broadcast_to(np.asarray(mu, dtype=float)[:, None],
                                   (self.count, self.tire.cells))
        state = None
        for _ in range(steps):
            state = self.step(dt, v_long, v_lat, v_c, fz, mu_cells)
        return state
