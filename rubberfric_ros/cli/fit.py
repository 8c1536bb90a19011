"""
The ``fit`` subcommand: material constants from test data.

``rubberfric fit hyperelastic CSV`` fits the four Lopez-Pamies constants (B1) to uniaxial
(stretch, nominal stress) data. ``rubberfric fit viscoelastic CSV`` is served by
:mod:`rubberfric_ros.cli.fit_viscoelastic`: its ``run_viscoelastic(args)`` does the work, and an
optional ``add_arguments(parser)`` adds its flags. The module is looked up without importing it
when the parser is built, and imported only when that kind runs (or has flags to add).
"""

import importlib
import importlib.util

from rubberfric_ros.cli.common import emit, UsageError

VISCOELASTIC_MODULE = 'rubberfric_ros.cli.fit_viscoelastic'


def add_parser(subparsers) -> None:
    """Register ``fit`` with its kinds ``hyperelastic`` and ``viscoelastic``."""
    parser = subparsers.add_parser('fit', help='fit material constants to test data',
                                   description=__doc__.strip().splitlines()[0])
    kinds = parser.add_subparsers(dest='kind', required=True)
    hyper = kinds.add_parser('hyperelastic', help='Lopez-Pamies constants from uniaxial data')
    hyper.add_argument('csv', help='CSV of stretch [-], nominal stress (unit from the header '
                       'suffix _mpa, _kpa or _pa; Pa without one)')
    hyper.add_argument('--json', action='store_true', help='print one JSON object')
    visco = kinds.add_parser('viscoelastic',
                             help="Payne constants from DMA data (frequency, amplitude, E', E'')")
    visco.add_argument('csv', help="CSV of frequency, strain amplitude, E', E''")
    visco.add_argument('--json', action='store_true', help='print one JSON object')
    if _viscoelastic_available():
        hook = getattr(importlib.import_module(VISCOELASTIC_MODULE), 'add_arguments', None)
        if hook is not None:
            hook(visco)
    parser.set_defaults(run=run)


def _viscoelastic_available() -> bool:
    try:
        return importlib.util.find_spec(VISCOELASTIC_MODULE) is not None
    except ImportError:
        return False


def run(args) -> int:
    """Run the requested fit and print the constants with the fit error."""
    if args.kind == 'viscoelastic':
        return run_viscoelastic(args)
    return run_hyperelastic(args)


def run_viscoelastic(args) -> int:
    """Hand over to rubberfric_ros.cli.fit_viscoelastic.run_viscoelastic, if it exists."""
    try:
        module = importlib.import_module(VISCOELASTIC_MODULE)
    except ModuleNotFoundError as exc:
        if exc.name != VISCOELASTIC_MODULE:
            raise
        raise UsageError('fit viscoelastic is not available in this build '
                         f'({VISCOELASTIC_MODULE} is missing)') from None
    return int(module.run_viscoelastic(args) or 0)


def run_hyperelastic(args) -> int:
    """Fit the Lopez-Pamies law to the CSV and print constants [Pa] and relative errors."""
    from rubberfric_ros.core.hyperelastic import fit_lopez_pamies, read_uniaxial_csv
    stretch, stress = read_uniaxial_csv(args.csv)
    try:
        fit = fit_lopez_pamies(stretch, stress)
    except ValueError as exc:
        # The reader's errors name the file and line; the fit's (too few points, stress of the
        # wrong sign, numbers the optimiser cannot start from) need the file too.
        raise ValueError(f'{args.csv}: cannot fit: {exc}') from None
    mat = fit.material
    out = {
        'stretch': [float(v) for v in stretch],
        'nominal_stress': [float(v) for v in stress],
        'model_stress': [float(v) for v in mat.uniaxial_nominal_stress(stretch)],
        'mu1': mat.mu1, 'mu2': mat.mu2, 'alpha1': mat.alpha1, 'alpha2': mat.alpha2,
        'mu0': mat.mu0,
        'mean_rel_error': fit.mean_rel_error, 'max_rel_error': fit.max_rel_error,
        'points': fit.points, 'units': 'Pa',
    }
    emit(out, args.json)
    return 0
