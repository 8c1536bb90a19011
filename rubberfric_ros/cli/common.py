"""Helpers shared by the subcommands: number lists, JSON and table output, errors."""

import argparse
import json
import math
import sys


class UsageError(Exception):
    """A mistake in what the user asked for; printed as one line, exit code 2."""


class OneLineArgumentParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr and exit code 2."""

    def error(self, message):
        """Print ``prog: error: message`` and exit 2 (no usage block, no traceback)."""
        sys.stderr.write(f'{self.prog}: error: {message}\n')
        raise SystemExit(2)


def float_list(text: str) -> list:
    """Parse ``'0,0.05,0.1'`` into floats; an argparse ``type=``."""
    try:
        values = [float(item) for item in text.split(',') if item.strip() != '']
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected comma-separated numbers, got {text!r}')
    if not values:
        raise argparse.ArgumentTypeError('expected at least one number')
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f'numbers must be finite, got {text!r}')
    return values


def emit(result: dict, as_json: bool, columns=None, out=None) -> None:
    """Print ``result`` as one JSON object or as a readable table of its list-valued columns."""
    out = out or sys.stdout
    if as_json:
        out.write(json.dumps(result, allow_nan=True) + '\n')
        return
    columns = columns or [k for k, v in result.items() if isinstance(v, list)]
    widths = [max(14, len(c) + 2) for c in columns]
    out.write(''.join(c.rjust(w) for c, w in zip(columns, widths)) + '\n')
    for row in zip(*(result[c] for c in columns)):
        out.write(''.join(f'{v:>{w}.6g}' for v, w in zip(row, widths)) + '\n')
    for key, value in result.items():
        if key not in columns:
            out.write(f'{key}: {value}\n')
