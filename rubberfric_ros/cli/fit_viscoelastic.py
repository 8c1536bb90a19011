"""
``rubberfric fit viscoelastic CSV``: Payne constants (D1, D2) from DMA data.

Sources: :mod:`rubberfric_ros.core.viscoelastic_fit`; the command-line contract in design.md.
``cli/fit.py`` registers the ``fit viscoelastic`` subcommand (positional ``csv``, ``--json``)
and calls :func:`run_viscoelastic`; :func:`add_arguments` adds this module's options.

CSV header: ``frequency_hz,strain_amplitude,storage_modulus_pa,loss_modulus_pa`` (or
``angular_frequency_rad_s`` first); one row per measurement; ``#`` lines are comments.
"""

from __future__ import annotations

import argparse

from rubberfric_ros.cli.common import emit, UsageError


def _has_dest(parser: argparse.ArgumentParser, dest: str) -> bool:
    return any(action.dest == dest for action in parser._actions)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``csv``, ``--json`` (when the caller has not) and ``--starts`` to ``parser``."""
    if not _has_dest(parser, 'csv'):
        parser.add_argument('csv', help='DMA data: frequency_hz, strain_amplitude, '
                                        'storage_modulus_pa, loss_modulus_pa')
    if not _has_dest(parser, 'json'):
        parser.add_argument('--json', action='store_true', help='print one JSON object')
    if not _has_dest(parser, 'starts'):
        parser.add_argument('--starts', type=int, default=12,
                            help='least-squares starting points (default 12)')


def run_viscoelastic(args) -> int:
    """Fit the Payne constants to ``args.csv`` and print them; return the exit code."""
    from rubberfric_ros.core.viscoelastic_fit import fit_payne, read_dma_csv

    starts = getattr(args, 'starts', 12)
    if starts is None or starts < 1:
        raise UsageError(f'--starts must be >= 1, got {starts!r}')
    data = read_dma_csv(args.csv)
    try:
        fit = fit_payne(data.omega, data.strain_amplitude, data.storage, data.loss,
                        starts=starts)
    except ValueError as exc:
        # As for the reader's errors: name the file (e.g. moduli of 1e300 Pa leave the
        # optimiser no starting box, which numpy words as 'high - low < 0').
        raise ValueError(f'{args.csv}: cannot fit: {exc}') from None
    result = fit.as_dict()
    if args.json:
        emit(result, True)
        return 0
    units = {'E0': 'Pa', 'E1': 'Pa', 'tau': 's', 'alpha': '-', 'c': '-', 'm': '-'}
    lines = [f'{name:>6} = {result[name]:.6g} {unit}' for name, unit in units.items()]
    lines.append(f'rms log error = {fit.rms_log_error:.4g}, max rel error = '
                 f'{fit.max_rel_error:.4g}, points = {fit.n_points}')
    print('\n'.join(lines))
    return 0
