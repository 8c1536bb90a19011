"""Flash temperature of sliding rubber: Jaeger half-space heating and its fixed point (E2, E4).

Sources: Persson, J. Phys.: Condens. Matter 18 (2006) 7789 (flash temperature, E1); Jaeger,
Proc. R. Soc. N.S.W. 76 (1942) 203 (surface flux into a half-space); thesis (Bhave 2016) section
5.7-5.8; project conventions in ``reference/physics.md`` E2-E4.

E2: all frictional power enters the rubber as a surface flux ``q = mu_H(T) sigma0 v``;
``dT = (2 q / kappa) sqrt(D_T t / pi)``, ``D_T = kappa / (rho c_p)``, heating time ``t = d / v``
(block scale, d the sliding distance) or ``t = lambda / (2 v)`` (asperity scale).
E4: ``T_new = T0 + dT(T)``, ``T <- (T + T_new)/2`` until ``|T_new - T| < tol``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from rubberfric_ros.core.hysteresis import (SelfAffineSurface, SinusoidSurface, Surface,
                                            hysteresis_friction)
from rubberfric_ros.core.viscoelastic import PayneFSLS
from rubberfric_ros.core.wlf import WLF

__all__ = [
    'ThermalProperties',
    'FlashResult',
    'FlashConvergenceError',
    'DEFAULT_WLF',
    'DEFAULT_SLIDING_DISTANCE',
    'HEATING_MODES',
    'heating_time',
    'temperature_rise',
    'flash_temperature',
]

DEFAULT_WLF = WLF.universal()          # universal constants re-referenced to 293.15 K
DEFAULT_SLIDING_DISTANCE = 0.1         # [m]
HEATING_MODES = ('block', 'asperity')


class FlashConvergenceError(RuntimeError):
    """The flash-temperature fixed point did not converge within ``max_iterations``."""


@dataclass(frozen=True)
class ThermalProperties:
    """Rubber thermal constants: ``conductivity`` [W/(m K)], ``density`` [kg/m^3], c_p [J/(kg K)]."""

    conductivity: float = 0.25
    density: float = 1100.0
    heat_capacity: float = 1800.0

    def __post_init__(self) -> None:
        for name in ('conductivity', 'density', 'heat_capacity'):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f'{name} must be finite and > 0, got {value!r}')

    @property
    def diffusivity(self) -> float:
        """Return the thermal diffusivity ``kappa / (rho c_p)`` [m^2/s]."""
        return self.conductivity / (self.density * self.heat_capacity)


@dataclass(frozen=True)
class FlashResult:
    """Converged flash state: ``mu`` [-], ``temperature`` [K], ``iterations`` (mu evaluations)."""

    mu: np.ndarray
    temperature: np.ndarray
    iterations: np.ndarray


def heating_time(surface: Surface, velocity: ArrayLike, sliding_distance: float = 0.1,
                 heating: str = 'block') -> np.ndarray:
    """Return the heating time [s]: ``d / v`` (block) or ``lambda / (2 v)`` (asperity).

    Speed [m/s], sliding distance d [m]; for a self-affine surface the asperity scale is
    ``xi_parallel`` (the largest asperity).
    """
    v = np.asarray(velocity, dtype=float)
    if heating == 'block':
        if not (math.isfinite(sliding_distance) and sliding_distance > 0.0):
            raise ValueError(f'sliding_distance must be finite and > 0 m, '
                             f'got {sliding_distance!r}')
        return sliding_distance / v
    if heating == 'asperity':
        if isinstance(surface, SinusoidSurface):
            scale = surface.wavelength
        elif isinstance(surface, SelfAffineSurface):
            scale = surface.xi_parallel
        else:
            raise ValueError(f'unknown surface {surface!r}')
        return scale / (2.0 * v)
    raise ValueError(f'heating must be one of {HEATING_MODES}, got {heating!r}')


def temperature_rise(mu: ArrayLike, normal_stress: float, velocity: ArrayLike,
                     time: ArrayLike, thermal: ThermalProperties) -> np.ndarray:
    """Return Jaeger's surface temperature rise dT [K] (E2) for flux ``mu sigma0 v`` [W/m^2]."""
    v = np.asarray(velocity, dtype=float)
    flux = np.asarray(mu, dtype=float) * normal_stress * v
    return (2.0 * flux / thermal.conductivity) * np.sqrt(
        thermal.diffusivity * np.asarray(time, dtype=float) / math.pi)


def flash_temperature(material: PayneFSLS, surface: Surface, velocity: ArrayLike,
                      strain_amplitude: ArrayLike, normal_stress: float,
                      background_temperature: ArrayLike = 293.15, wlf: WLF = DEFAULT_WLF,
                      thermal: ThermalProperties = ThermalProperties(),
                      sliding_distance: float = DEFAULT_SLIDING_DISTANCE,
                      heating: str = 'block', tolerance: float = 1e-6,
                      max_iterations: int = 500) -> FlashResult:
    """Return the self-consistent flash temperature and friction (E2 + E4), vectorised.

    Speed [m/s], amplitude [-], sigma0 [Pa], background T0 [K], d [m], tolerance [K]; the
    inputs broadcast. ``iterations`` counts mu evaluations per point. Raises
    :class:`FlashConvergenceError` (a RuntimeError) if any point needs more than
    ``max_iterations``.
    """
    if not (math.isfinite(tolerance) and tolerance > 0.0):
        raise ValueError(f'tolerance must be finite and > 0 K, got {tolerance!r}')
    if int(max_iterations) < 1:
        raise ValueError(f'max_iterations must be >= 1, got {max_iterations!r}')
    v, eps, t0 = np.broadcast_arrays(np.asarray(velocity, dtype=float),
                                     np.asarray(strain_amplitude, dtype=float),
                                     np.asarray(background_temperature, dtype=float))
    shape = v.shape
    v, eps, t0 = v.ravel(), eps.ravel(), t0.ravel()
    if not np.all(np.isfinite(t0)):
        raise ValueError(f'background_temperature must be finite, got {background_temperature!r}')
    wlf.log10_shift(t0)  # rejects a background temperature in the WLF singular range early
    time = heating_time(surface, v, sliding_distance, heating)
    temp = t0.copy()
    mu = np.empty_like(v)
    iterations = np.zeros(v.shape, dtype=int)
    active = np.arange(v.size)
    for step in range(1, int(max_iterations) + 1):
        t_act = temp[active]
        mu_act = hysteresis_friction(material, surface, v[active], eps[active], normal_stress,
                                     t_act, wlf)
        t_new = t0[active] + temperature_rise(mu_act, normal_stress, v[active], time[active],
                                              thermal)
        done = np.abs(t_new - t_act) < tolerance
        mu[active[done]] = mu_act[done]
        iterations[active[done]] = step
        # under-relaxation: dmu/dT < 0 makes the plain iteration oscillate; the average damps it
        temp[active[~done]] = 0.5 * (t_act[~done] + t_new[~done])
        active = active[~done]
        if active.size == 0:
            break
        if not np.all(np.isfinite(temp[active])):
            break
    if active.size:
        worst = active[0]
        raise FlashConvergenceError(
            f'flash temperature did not converge within {max_iterations} iterations at '
            f'{active.size} point(s), e.g. velocity {v[worst]:g} m/s, strain amplitude '
            f'{eps[worst]:g}, T0 {t0[worst]:g} K (last T {temp[worst]:g} K)')
    return FlashResult(mu=mu.reshape(shape), temperature=temp.reshape(shape),
                       iterations=iterations.reshape(shape))
