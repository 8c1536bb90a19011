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
``rubberfric calibrate BAG... --params FILE --out FILE``: learn the tire from recorded drives.

The bags run, one after another in the order given, through one estimator configured by
``--params`` (the node's code path, as ``rubberfric evaluate``), so what it learns in one bag
carries to the next. The learned calibration is written to ``--out`` as a parameters file in
the ``vehicle.yaml`` layout (the input file's values, the learned ones in place of their
priors), the file ``~/save_calibration`` writes live; a table of what was learned goes to
standard output.
"""

import io
import math
from pathlib import Path
import sys

from rubberfric_ros.cli.common import UsageError


def add_parser(subparsers) -> None:
    """Register ``calibrate`` with the ``rubberfric`` parser."""
    parser = subparsers.add_parser(
        'calibrate', help='learn the calibration of the tires from recorded bags',
        description=__doc__.strip().splitlines()[0])
    parser.add_argument('bags', nargs='+', metavar='BAG',
                        help='bag folders or .mcap files, in drive order; a folder that is no '
                             'bag stands for every bag below it')
    parser.add_argument('--params', metavar='FILE', required=True,
                        help='ROS parameters file the drive starts from (vehicle.yaml layout)')
    parser.add_argument('--out', metavar='FILE', required=True,
                        help='parameters file to write the learned calibration to')
    parser.set_defaults(run=run)


def _row(cal) -> str:
    def show(value, std, digits):
        if not math.isfinite(value):
            return '-'
        return f'{value:.{digits}f} +- {std:.{digits}f}' if math.isfinite(std) else \
            f'{value:.{digits}f}'
    eta = cal.effective_radius_deflection
    return (f'{cal.tire or "-":6} {cal.passes:7d}  '
            f'{show(cal.load_law_exponent, cal.load_law_exponent_std, 3):>16}  '
            f'{show(cal.static_load, cal.static_load_std, 0):>14}  '
            f'{show(cal.load_transfer_x, cal.load_transfer_x_std, 0):>12}  '
            f'{show(cal.load_transfer_y, cal.load_transfer_y_std, 0):>12}  '
            f'{show(cal.tread_gain, cal.tread_gain_std, 3):>14}  '
            f'{show(1e3 * cal.effective_radius, 1e3 * cal.effective_radius_std, 2):>16}  '
            f'{show(eta, cal.effective_radius_deflection_std, 3):>14}  '
            f'{show(cal.relaxation_length, cal.relaxation_length_std, 3):>14}  '
            f'{show(cal.static_friction, cal.static_friction_std, 3):>14}  '
            f'{show(cal.sliding_fall, cal.sliding_fall_std, 3):>14}  '
            f'{show(cal.pressure_tilt, cal.pressure_tilt_std, 3):>14}')


def run(args) -> int:
    """Run the bags through one estimator; write the calibration; 1 when a bag failed."""
    from rubberfric_ros.analysis.batch import find_bags
    from rubberfric_ros.analysis.offline import evaluate_bag, EvaluateError
    from rubberfric_ros.analysis.paramfile import ParameterFileError, vehicle_setup
    from rubberfric_ros.core.estimation.calibration import learned_calibration
    from rubberfric_ros.support.calibration_file import parameters_document

    if not Path(args.params).is_file():
        raise UsageError(f'parameters file {args.params} does not exist')
    out = Path(args.out)
    if out.is_dir():
        raise UsageError(f'--out {out} is a folder; give the file to write')
    if not out.parent.is_dir():
        raise UsageError(f'--out {out}: folder {out.parent} does not exist')
    try:
        setup = vehicle_setup(args.params)
    except ParameterFileError as error:
        raise UsageError(str(error)) from None
    if len(setup.nodes) != 1:
        raise UsageError(f'{args.params}: calibrate needs one estimator node (the vehicle.yaml '
                         f'layout), the file has {len(setup.nodes)}')
    bags = []
    for argument in args.bags:
        found = find_bags(argument)
        if not found:
            raise UsageError(f'{argument}: no bag (no metadata.yaml or .mcap)')
        bags.extend(found)
    try:
        vehicle = setup.estimator()
    except (TypeError, ValueError) as error:
        raise UsageError(f'parameters {args.params}: {error}') from None
    failed = 0
    for bag in bags:
        try:
            evaluate_bag(bag, setup, io.BytesIO(), io.BytesIO(), vehicle=vehicle)
        except EvaluateError as error:
            sys.stderr.write(f'rubberfric calibrate: {error}\n')
            failed += 1
            continue
        # Cycles still waiting at the end of a bag were completed by its flush.
    learned = learned_calibration(vehicle)
    node = setup.nodes[0]
    node_values = {k: v for k, v in setup.node[node].items() if k != 'tires'}
    tires = () if setup.tires == ('',) else setup.tires
    # A node at the root is keyed for any namespace, as synth's vehicle.yaml is.
    key = f'/**{node}' if node.count('/') == 1 else node
    text = parameters_document(key, node_values, setup.values, tires, learned,
                               f'Learned by rubberfric calibrate from {len(bags) - failed} '
                               f'bag(s), starting from {args.params}.')
    partial = out.with_name(out.name + '.partial')
    partial.write_text(text, encoding='utf-8')
    partial.replace(out)
    sys.stdout.write(f'{"tire":6} {"passes":>7}  {"load-law slope":>16}  {"static Fz [N]":>14}  '
                     f'{"c1 [N s2/m]":>12}  {"c2 [N s2/m]":>12}  {"tread gain":>14}  '
                     f'{"R_e [mm]":>16}  {"R_e fall eta":>14}  {"sigma [m]":>14}  '
                     f'{"mu static":>14}  {"fall f":>14}  {"tilt k0":>14}\n')
    for cal in learned.values():
        sys.stdout.write(_row(cal) + '\n')
    mass = next(iter(learned.values())).vehicle_mass if learned else math.nan
    if math.isfinite(mass):
        std = next(iter(learned.values())).vehicle_mass_std
        sys.stdout.write(f'vehicle mass {mass:.1f} +- {std:.1f} kg\n')
    sys.stdout.write(f'wrote {out}\n')
    if failed:
        sys.stderr.write(f'rubberfric calibrate: {failed} of {len(bags)} bags failed\n')
        return 1
    return 0
