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
``rubberfric synth SCENARIO OUTDIR``: a synthetic smart-tire bag with ground truth.

Writes OUTDIR as a rosbag2 MCAP bag (metadata.yaml + OUTDIR.mcap) and, inside it beside the
MCAP file, ``params.yaml`` (four single-tire estimators) and ``vehicle.yaml`` (one estimator for
the four tires), both from the world's calibration. ``--world realistic`` (the default) has
physics the estimator does not share; ``--world ideal`` is the generator of version 0.1, whose
ground truth is the estimator's own model (self-consistency only). The same command gives the
same bytes; the command, world, scenario, seed and every parameter are in the bag's metadata.
"""

import argparse
import os

from rubberfric_ros.cli.common import UsageError
from rubberfric_ros.support.args import finite, float_list, seed

SCENARIO_HELP = {
    'braking': 'straight-line braking at constant slip (front -0.03, rear -0.02)',
    'acceleration': 'rear-wheel-drive traction at slip +0.03, front wheels free rolling',
    'cornering': 'steady left turn (realistic: 20 m/s at about 0.75 g)',
    'braking_in_turn': 'left turn, then braking at slip -0.015 while turning',
    'low_mu_patch': 'braking across a wet stretch (lower mu) mid-run',
    'mu_step': 'realistic world only: braking from dry onto wet asphalt at speed',
    'split_mu': 'realistic world only: braking with the left wheels on ice',
    'slalom': 'realistic world only: slalom at 20 m/s, alternating load transfer',
    'test_drive': 'realistic world only: 18 s, a tall car: ordinary driving with lane changes '
                  'while braking, then a turn, braking in it and a step onto wet road',
}
IDEAL_SCENARIOS = ('braking', 'acceleration', 'cornering', 'braking_in_turn', 'low_mu_patch')
WORLDS = ('realistic', 'ideal')
DEFAULT_TIRE = 'table1'
DEFAULT_MATERIAL = 'filled_tread_illustrative'
# Options of one world only: given with the other one, they are a mistake.
_IDEAL_ONLY = ('tire', 'normal_load')
_REALISTIC_ONLY = ('ice_mu', 'mass', 'cog_height', 'cog_to_front', 'wheelbase', 'track',
                   'roll_share_front', 'pressure_exponent', 'pressure_shift',
                   'tread_correlation', 'tread_gain_error', 'suspension', 'laws',
                   'calibration', 'contact_law', 'contact_exponent', 'vertical_stiffness',
                   'stiffness_quadratic', 'pressure_law', 'friction_law', 'radius_law',
                   'relaxation_law', 'edge_bias')
LAW_SETS = ('real', 'contract')
CALIBRATIONS = ('nominal', 'exact')
# Options whose value the realistic world reads as one number for all four tires or four
# (fl, fr, rl, rr).
_PER_TIRE = ('tread_gain_error', 'edge_bias')


def per_tire(text: str):
    """Parse one number or four comma-separated ones (fl, fr, rl, rr) (argparse ``type=``)."""
    values = float_list(text)
    if len(values) == 1:
        return values[0]
    if len(values) != 4:
        raise argparse.ArgumentTypeError(f'expected one number or four (fl,fr,rl,rr), got '
                                         f'{text!r}')
    return tuple(values)


def add_parser(subparsers) -> None:
    """Register ``synth`` with the ``rubberfric`` parser."""
    parser = subparsers.add_parser(
        'synth', help='a synthetic sensor bag with ground truth',
        description='Write a synthetic smart-tire sensor bag (rosbag2 MCAP) with ground truth, '
                    'params.yaml for four single-tire estimators and vehicle.yaml for one.')
    parser.add_argument('scenario', choices=sorted(SCENARIO_HELP),
                        help='; '.join(f'{k}: {v}' for k, v in SCENARIO_HELP.items()))
    parser.add_argument('outdir', help='bag folder to create')
    parser.add_argument('--world', choices=WORLDS, default='realistic',
                        help='realistic (default): physics of its own; ideal: the 0.1 '
                             "generator, ground truth from the estimator's own model")
    parser.add_argument('--seed', type=seed, default=0, help='noise seed (default 0)')
    parser.add_argument('--duration', type=finite,
                        help='length of the run [s], 2 to 120 (default: 6; test_drive 18)')
    parser.add_argument('--tire', help=f'ideal world: tire preset from config/tires.yaml '
                                       f'(default {DEFAULT_TIRE})')
    parser.add_argument('--material', default=DEFAULT_MATERIAL,
                        help=f'tread material preset (default {DEFAULT_MATERIAL})')
    parser.add_argument('--normal-load', type=finite,
                        help='ideal world: static normal load of every tire [N] (default: the '
                             'preset)')
    parser.add_argument('--mu', type=finite,
                        help='friction: ideal world the tire mu (default: preset), realistic '
                             'world the dry road (default 1.05)')
    parser.add_argument('--tread-thickness', type=finite,
                        help='tread thickness L0 [m] (default: the preset / 0.008)')
    parser.add_argument('--effective-radius', type=finite,
                        help='rolling radius R_e [m] (default: the preset radius / 0.305)')
    parser.add_argument('--wet-mu', type=finite,
                        help='friction of wet road (default: 0.5 ideal, 0.55 realistic)')
    parser.add_argument('--ice-mu', type=finite,
                        help='realistic world: friction of the ice of split_mu (default 0.15)')
    parser.add_argument('--mass', type=finite,
                        help='realistic world: vehicle mass [kg] (default 1450)')
    parser.add_argument('--cog-height', type=finite,
                        help='realistic world: height of the centre of gravity [m] (default '
                             '0.55)')
    parser.add_argument('--cog-to-front', type=finite,
                        help='realistic world: centre of gravity behind the front axle [m] '
                             '(default 1.08)')
    parser.add_argument('--wheelbase', type=finite,
                        help='realistic world: wheelbase [m] (default 2.70)')
    parser.add_argument('--track', type=finite,
                        help='realistic world: track of both axles [m] (default 1.58 front, '
                             '1.56 rear)')
    parser.add_argument('--roll-share-front', type=finite,
                        help='realistic world: front share of the roll stiffness (default '
                             '0.55)')
    parser.add_argument('--pressure-exponent', type=finite,
                        help='realistic world: exponent n of the contact pressure '
                             '1 - |2u - 1|^n (default 4; 2 = parabola)')
    parser.add_argument('--pressure-shift', type=finite,
                        help='realistic world: forward shift of the pressure centroid per unit '
                             'speed, in contact lengths per m/s (default 6e-4; 0 = none)')
    parser.add_argument('--tread-correlation', type=finite,
                        help='realistic world: AR(1) coefficient of the tread noise along a '
                             'pass (default 0.8)')
    parser.add_argument('--tread-gain-error', type=per_tire,
                        help='realistic world: relative gain error of the tread sensor, one '
                             'value or four (fl,fr,rl,rr) (default with --laws real: '
                             '0.05,-0.04,0.03,-0.02; contract: 0)')
    parser.add_argument('--edge-bias', type=per_tire,
                        help="realistic world: bias of the tread sensor's contact length [m], "
                             'one value or four (default with --laws real: '
                             '0.0015,0.001,0.0015,-0.0005; contract: 0)')
    parser.add_argument('--laws', choices=LAW_SETS,
                        help='realistic world: real (default): laws from tire-model practice, '
                             "none the estimator's (MF-Swift contact length, progressive "
                             'stiffness, beta pressure leaning forward with speed, Stribeck '
                             'friction, MF rolling radius and relaxation length, biased tread '
                             "sensors); contract: the version 0.2 world, the estimator's own "
                             'contact and pressure laws (self-consistency)')
    parser.add_argument('--calibration', choices=CALIBRATIONS,
                        help='realistic world: what vehicle.yaml and params.yaml give the '
                             'estimator: nominal (default): what a user has (corner weights, '
                             'R0 and R_e at the static load, a one-point load calibration with '
                             "the sensor's contact length, vehicle_mass, nominal relaxation "
                             "length); exact: the world's own constants (self-consistency)")
    parser.add_argument('--contact-law', choices=('swift', 'power', 'chord'),
                        help='realistic world: contact length from load: swift (MF-Swift '
                             'half-length, default), power (l ~ Fz^n), chord (the rigid ring, '
                             "the estimator's law)")
    parser.add_argument('--contact-exponent', type=finite,
                        help='realistic world: exponent n of the power contact law (default '
                             '0.65)')
    parser.add_argument('--vertical-stiffness', type=finite,
                        help='realistic world: linear vertical stiffness k1 [N/m] (default '
                             '2.4e5; contract 4e5)')
    parser.add_argument('--stiffness-quadratic', type=finite,
                        help='realistic world: quadratic stiffness k2 [N/m^2] of Fz = k1 d + '
                             'k2 d^2 (default 1.2e6; 0 = linear)')
    parser.add_argument('--pressure-law', choices=('beta', 'warp'),
                        help='realistic world: contact pressure: beta (u^a (1-u)^b leaning '
                             'forward with speed, default) or warp (the 0.2 world)')
    parser.add_argument('--friction-law', choices=('stribeck', 'linear', 'exponential'),
                        help='realistic world: fall of the sliding friction with sliding speed '
                             '(default stribeck)')
    parser.add_argument('--radius-law', choices=('mf', 'third', 'constant'),
                        help='realistic world: rolling radius against load: mf (default), '
                             'third (R0 - delta/3), constant (--effective-radius)')
    parser.add_argument('--relaxation-law', choices=('mf', 'carcass'),
                        help='realistic world: relaxation length against load: mf (MF 6.1, '
                             'default) or carcass (constant carcass stiffness)')
    parser.add_argument('--suspension', choices=('dynamic', 'quasi_static'),
                        help='realistic world: load transfer through roll and pitch dynamics '
                             '(default) or quasi-static')
    parser.add_argument('--wheel-rate', type=finite, default=500.0,
                        help='wheel-speed rate [Hz] (default 500)')
    parser.add_argument('--velocity-rate', type=finite, default=100.0,
                        help='body-velocity rate [Hz] (default 100)')
    parser.add_argument('--steering-rate', type=finite, default=100.0,
                        help='steering rate [Hz] (default 100)')
    parser.add_argument('--truth-rate', type=finite, default=100.0,
                        help='ground-truth rate [Hz] (default 100)')
    parser.add_argument('--tread-samples', type=int, default=32,
                        help='samples per tread-element profile (default 32)')
    parser.add_argument('--noise', type=finite, default=1.0,
                        help='scale of every sensor noise and bias (default 1; 0 = noiseless)')
    parser.add_argument('--force', action='store_true', help='replace an existing OUTDIR')
    parser.set_defaults(run=run)


# Options that change the bag, in the order the canonical command lists them.
_COMMAND_OPTIONS = ('world', 'seed', 'duration', 'tire', 'material', 'normal_load', 'mu',
                    'tread_thickness', 'effective_radius', 'wet_mu', 'ice_mu', 'mass',
                    'cog_height', 'cog_to_front', 'wheelbase', 'track', 'roll_share_front',
                    'pressure_exponent', 'pressure_shift', 'tread_correlation',
                    'tread_gain_error', 'edge_bias', 'laws', 'calibration', 'contact_law',
                    'contact_exponent', 'vertical_stiffness', 'stiffness_quadratic',
                    'pressure_law', 'friction_law', 'radius_law', 'relaxation_law',
                    'suspension', 'wheel_rate', 'velocity_rate', 'steering_rate', 'truth_rate',
                    'tread_samples', 'noise')
_DEFAULTS = {'world': 'realistic', 'seed': 0, 'material': DEFAULT_MATERIAL, 'wheel_rate': 500.0,
             'velocity_rate': 100.0, 'steering_rate': 100.0, 'truth_rate': 100.0,
             'tread_samples': 32, 'noise': 1.0}


def canonical_command(args, outdir: str = '<OUTDIR>') -> str:
    """Return the command that regenerates the bag (options that differ from the defaults)."""
    words = ['rubberfric', 'synth', args.scenario, outdir]
    for name in _COMMAND_OPTIONS:
        value = getattr(args, name)
        if value is None or (name in _DEFAULTS and value == _DEFAULTS[name]):
            continue
        if isinstance(value, tuple):
            text = ','.join(f'{v:g}' for v in value)
        else:
            text = f'{value:g}' if isinstance(value, float) else str(value)
        words += ['--' + name.replace('_', '-'), text]
    return ' '.join(words)


def _check_world(args) -> None:
    """Refuse options of the other world and scenarios the ideal world does not have."""
    other = _REALISTIC_ONLY if args.world == 'ideal' else _IDEAL_ONLY
    for name in other:
        if getattr(args, name) is not None:
            world = 'realistic' if args.world == 'ideal' else 'ideal'
            raise UsageError(f'--{name.replace("_", "-")} applies to --world {world} only')
    if args.world == 'ideal' and args.scenario not in IDEAL_SCENARIOS:
        raise UsageError(f'scenario {args.scenario} needs --world realistic (the ideal world '
                         f'has {", ".join(IDEAL_SCENARIOS)})')
    if not 0.0 <= args.noise <= 100.0:
        raise UsageError(f'--noise must be in [0, 100], got {args.noise!r}')


def _material(args):
    from rubberfric_ros.support import presets
    return presets.preset('material', args.material)


def _build_ideal(args):
    from rubberfric_ros.support import presets
    from rubberfric_ros.core.tire.hyperelastic import LopezPamies
    from rubberfric_ros.sim.ideal import generate, SensorSpec, TireSpec

    tire_name = args.tire or DEFAULT_TIRE
    tire_preset = presets.preset('tire', tire_name)
    material_preset = _material(args)
    material = LopezPamies(float(material_preset['mu1']), float(material_preset['mu2']),
                           float(material_preset['alpha1']), float(material_preset['alpha2']))
    tire = TireSpec(
        normal_load=float(args.normal_load if args.normal_load is not None
                          else tire_preset['normal_load']),
        mu=float(args.mu if args.mu is not None else tire_preset['mu']),
        width=float(tire_preset['width']), length=float(tire_preset['length']),
        tread_thickness=float(args.tread_thickness if args.tread_thickness is not None
                              else tire_preset['tread_thickness']),
        radius=float(tire_preset.get('radius', 0.4064)),
        effective_radius=float(args.effective_radius or 0.0))
    base = SensorSpec()
    scale = args.noise
    sensors = SensorSpec(
        wheel_rate=args.wheel_rate, velocity_rate=args.velocity_rate,
        steering_rate=args.steering_rate, truth_rate=args.truth_rate,
        tread_samples=args.tread_samples,
        wheel_speed_noise=base.wheel_speed_noise * scale,
        velocity_noise=base.velocity_noise * scale, yaw_rate_noise=base.yaw_rate_noise * scale,
        steering_noise=base.steering_noise * scale, tread_noise=base.tread_noise * scale)
    data = generate(args.scenario, material, tire, seed=args.seed, duration=args.duration,
                    sensors=sensors, wet_mu=0.5 if args.wet_mu is None else args.wet_mu)
    data.parameters['tire_preset'] = tire_name
    return data


def _build_realistic(args):
    from dataclasses import replace

    from rubberfric_ros.sim import realistic
    from rubberfric_ros.sim.patch import TireSpec
    from rubberfric_ros.sim.rubber import ShearRubber
    from rubberfric_ros.sim.sensors import SensorSpec

    preset = _material(args)
    rubber = ShearRubber(float(preset['mu1']), float(preset['mu2']), float(preset['alpha1']),
                         float(preset['alpha2']))
    contract = args.laws == 'contract'
    tire_changes = {key: value for key, value in (
        ('tread_thickness', args.tread_thickness), ('effective_radius', args.effective_radius),
        ('pressure_exponent', args.pressure_exponent),
        ('pressure_shift', args.pressure_shift), ('contact_law', args.contact_law),
        ('contact_exponent', args.contact_exponent),
        ('vertical_stiffness', args.vertical_stiffness),
        ('stiffness_quadratic', args.stiffness_quadratic),
        ('pressure_law', args.pressure_law), ('friction_law', args.friction_law),
        ('radius_law', args.radius_law), ('relaxation_law', args.relaxation_law))
        if value is not None}
    tire = TireSpec.contract(**tire_changes) if contract else TireSpec(**tire_changes)
    if args.effective_radius is not None and tire.radius_law != 'constant':
        raise UsageError('--effective-radius needs --radius-law constant (the rolling radius '
                         f'follows the load by the {tire.radius_law} law)')
    vehicle_changes = {key: value for key, value in (
        ('mass', args.mass), ('cog_height', args.cog_height),
        ('cog_to_front', args.cog_to_front), ('wheelbase', args.wheelbase),
        ('track_front', args.track), ('track_rear', args.track),
        ('roll_share_front', args.roll_share_front), ('suspension', args.suspension))
        if value is not None}
    vehicle = realistic.scenario_vehicle(args.scenario, **vehicle_changes)
    world_changes = {key: value for key, value in (
        ('dry_mu', args.mu), ('wet_mu', args.wet_mu), ('ice_mu', args.ice_mu))
        if value is not None}
    world = replace(realistic.WorldSpec(), **world_changes)
    sensor_changes = {} if contract else dict(realistic.SENSOR_ERRORS)
    sensor_changes.update({key: value for key, value in (
        ('tread_correlation', args.tread_correlation),
        ('tread_gain_error', args.tread_gain_error), ('edge_bias', args.edge_bias))
        if value is not None})
    sensors = replace(SensorSpec(), wheel_rate=args.wheel_rate,
                      velocity_rate=args.velocity_rate, steering_rate=args.steering_rate,
                      truth_rate=args.truth_rate, tread_samples=args.tread_samples,
                      **sensor_changes).scaled(args.noise)
    data = realistic.generate(args.scenario, seed=args.seed, duration=args.duration,
                              vehicle=vehicle, tire=tire, rubber=rubber, sensors=sensors,
                              world=world, calibration_mode=args.calibration or 'nominal')
    data.parameters['law_set'] = args.laws or 'real'
    return data


def build(args):
    """Return the :class:`SynthData` the parsed ``args`` ask for (raises ValueError)."""
    _check_world(args)
    data = _build_ideal(args) if args.world == 'ideal' else _build_realistic(args)
    data.parameters['material_preset'] = args.material
    return data


def _check_outdir(args) -> None:
    """Refuse an OUTDIR that cannot be written before spending seconds on the world."""
    from pathlib import Path
    out = Path(args.outdir)
    if out.exists() and not args.force and not (out.is_dir() and not any(out.iterdir())):
        raise UsageError(f'{out} exists already; choose a new folder (or --force)')
    ancestor = out.parent
    while not ancestor.exists() and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise UsageError(f'cannot create {out}: {ancestor} is not a folder')
    # Permission bits say little for root or on special file systems: try it, and leave nothing.
    import tempfile
    try:
        os.rmdir(tempfile.mkdtemp(prefix='.rubberfric-probe-', dir=ancestor))
    except OSError as exc:
        raise UsageError(f'cannot create {out}: {exc.strerror or exc}') from None


def run(args) -> int:
    """Write the bag and its parameter files; print where and what."""
    from rubberfric_ros.bag import BagError
    from rubberfric_ros.sim.bagfile import write_synth_bag

    _check_world(args)
    _check_outdir(args)
    data = build(args)
    try:
        path = write_synth_bag(data, args.outdir, canonical_command(args), overwrite=args.force)
    except BagError as exc:
        raise UsageError(str(exc)) from None
    counts = (f'{data.wheel_speed.stamps.size} wheel-speed, {data.velocity.stamps.size} velocity, '
              f'{data.steering.stamps.size} steering, '
              f'{sum(t.stamps.size for t in data.tread.values())} tread messages')
    print(f'wrote {path} ({data.world} world, {data.scenario}, seed {data.seed}, '
          f'{data.duration:g} s: {counts}) and {path}/params.yaml, {path}/vehicle.yaml')
    return 0
