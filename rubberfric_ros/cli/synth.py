"""
``rubberfric synth SCENARIO OUTDIR``: a synthetic smart-tire bag with ground truth.

Writes OUTDIR as a rosbag2 MCAP bag (metadata.yaml + OUTDIR.mcap) and, inside it beside the
MCAP file, ``params.yaml`` for the four estimators. The same command gives the same bytes; the
command, scenario, seed and every parameter are in the bag's metadata.
"""

import argparse
import math

from rubberfric_ros.cli.common import UsageError

SCENARIO_HELP = {
    'braking': 'straight-line braking at constant slip (front -0.03, rear -0.02)',
    'acceleration': 'rear-wheel-drive traction at slip +0.03, front wheels free rolling',
    'cornering': 'steady left turn at 20 m/s, slip angles front 0.035 rad, rear 0.03 rad',
    'braking_in_turn': 'left turn, then braking at slip -0.015 while turning',
    'low_mu_patch': 'braking at slip -0.015 across a wet stretch (lower mu) mid-run',
}
DEFAULT_TIRE = 'table1'
DEFAULT_MATERIAL = 'filled_tread_illustrative'


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected a number, got {text!r}') from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f'expected a finite number, got {text!r}')
    return value


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected an integer, got {text!r}') from None
    if not 0 <= value < 2 ** 63:
        raise argparse.ArgumentTypeError(f'seed must be in [0, 2^63), got {text!r}')
    return value


def add_parser(subparsers) -> None:
    """Register ``synth`` with the ``rubberfric`` parser."""
    parser = subparsers.add_parser(
        'synth', help='a synthetic sensor bag with ground truth',
        description='Write a synthetic smart-tire sensor bag (rosbag2 MCAP) with ground truth '
                    'and params.yaml for the four estimators.')
    parser.add_argument('scenario', choices=sorted(SCENARIO_HELP),
                        help='; '.join(f'{k}: {v}' for k, v in SCENARIO_HELP.items()))
    parser.add_argument('outdir', help='bag folder to create')
    parser.add_argument('--seed', type=_seed, default=0, help='noise seed (default 0)')
    parser.add_argument('--duration', type=_number,
                        help='length of the run [s], 2 to 120 (default: 6)')
    parser.add_argument('--tire', default=DEFAULT_TIRE,
                        help=f'tire preset from config/tires.yaml (default {DEFAULT_TIRE})')
    parser.add_argument('--material', default=DEFAULT_MATERIAL,
                        help=f'tread material preset (default {DEFAULT_MATERIAL})')
    parser.add_argument('--normal-load', type=_number,
                        help='static normal load of every tire [N] (default: the preset)')
    parser.add_argument('--mu', type=_number, help='dry friction coefficient (default: preset)')
    parser.add_argument('--tread-thickness', type=_number,
                        help='tread thickness L0 [m] (default: the preset)')
    parser.add_argument('--effective-radius', type=_number,
                        help='rolling radius R_e [m] (default: the preset radius)')
    parser.add_argument('--wet-mu', type=_number, default=0.5,
                        help='friction of the wet stretch of low_mu_patch (default 0.5)')
    parser.add_argument('--wheel-rate', type=_number, default=500.0,
                        help='wheel-speed rate [Hz] (default 500)')
    parser.add_argument('--velocity-rate', type=_number, default=100.0,
                        help='body-velocity rate [Hz] (default 100)')
    parser.add_argument('--steering-rate', type=_number, default=100.0,
                        help='steering rate [Hz] (default 100)')
    parser.add_argument('--truth-rate', type=_number, default=100.0,
                        help='ground-truth rate [Hz] (default 100)')
    parser.add_argument('--tread-samples', type=int, default=32,
                        help='samples per tread-element profile (default 32)')
    parser.add_argument('--noise', type=_number, default=1.0,
                        help='scale of every sensor noise (default 1; 0 = noiseless)')
    parser.add_argument('--force', action='store_true', help='replace an existing OUTDIR')
    parser.set_defaults(run=run)


# Options that change the bag, in the order the canonical command lists them.
_COMMAND_OPTIONS = ('seed', 'duration', 'tire', 'material', 'normal_load', 'mu',
                    'tread_thickness', 'effective_radius', 'wet_mu', 'wheel_rate',
                    'velocity_rate', 'steering_rate', 'truth_rate', 'tread_samples', 'noise')
_DEFAULTS = {'seed': 0, 'tire': DEFAULT_TIRE, 'material': DEFAULT_MATERIAL, 'wet_mu': 0.5,
             'wheel_rate': 500.0, 'velocity_rate': 100.0, 'steering_rate': 100.0,
             'truth_rate': 100.0, 'tread_samples': 32, 'noise': 1.0}


def canonical_command(args, outdir: str = '<OUTDIR>') -> str:
    """Return the command that regenerates the bag (options that differ from the defaults)."""
    words = ['rubberfric', 'synth', args.scenario, outdir]
    for name in _COMMAND_OPTIONS:
        value = getattr(args, name)
        if value is None or (name in _DEFAULTS and value == _DEFAULTS[name]):
            continue
        words += ['--' + name.replace('_', '-'), f'{value:g}' if isinstance(value, float)
                  else str(value)]
    return ' '.join(words)


def build(args):
    """Return the :class:`SynthData` the parsed ``args`` ask for (raises ValueError)."""
    from rubberfric_ros import presets
    from rubberfric_ros.core.hyperelastic import LopezPamies
    from rubberfric_ros.core.synth import generate, SensorSpec, TireSpec

    tire_preset = presets.preset('tire', args.tire)
    material_preset = presets.preset('material', args.material)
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
    if not 0.0 <= args.noise <= 100.0:
        raise ValueError(f'--noise must be in [0, 100], got {args.noise!r}')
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
                    sensors=sensors, wet_mu=args.wet_mu)
    data.parameters['material_preset'] = args.material
    data.parameters['tire_preset'] = args.tire
    return data


def run(args) -> int:
    """Write the bag and its params.yaml; print where and what."""
    from rubberfric_ros.bag import BagError
    from rubberfric_ros.bag.synthbag import write_synth_bag

    data = build(args)
    try:
        path = write_synth_bag(data, args.outdir, canonical_command(args), overwrite=args.force)
    except BagError as exc:
        raise UsageError(str(exc)) from None
    counts = (f'{data.wheel_speed.stamps.size} wheel-speed, {data.velocity.stamps.size} velocity, '
              f'{data.steering.stamps.size} steering, '
              f'{sum(t.stamps.size for t in data.tread.values())} tread messages')
    print(f'wrote {path} ({data.scenario}, seed {data.seed}, {data.duration:g} s: {counts}) '
          f'and {path}/params.yaml')
    return 0
