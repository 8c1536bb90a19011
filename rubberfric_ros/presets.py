"""
Named presets (materials, tire cases, viscoelastic sets, surfaces) from ``config/*.yaml``.

Each preset file maps a name to a flat mapping of SI values plus a ``label`` and a ``source``.
Files are found in the source checkout first, then in the installed share folder, so the command
line works from a clone and from an install alike.
"""

import functools
import os
from pathlib import Path
import sys

import yaml

PRESET_FILES = {
    'material': 'materials.yaml',
    'tire': 'tires.yaml',
    'viscoelastic': 'viscoelastic.yaml',
    'surface': 'surfaces.yaml',
}


def config_dir() -> Path:
    """Return the folder holding the preset files (``RUBBERFRIC_CONFIG`` overrides)."""
    candidates = []
    if os.environ.get('RUBBERFRIC_CONFIG'):
        candidates.append(Path(os.environ['RUBBERFRIC_CONFIG']))
    candidates.append(Path(__file__).resolve().parent.parent / 'config')
    candidates.append(Path(sys.prefix) / 'share' / 'rubberfric_ros' / 'config')
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            candidates.append(Path(prefix) / 'share' / 'rubberfric_ros' / 'config')
    for candidate in candidates:
        if (candidate / 'estimator.yaml').is_file() or (candidate / 'materials.yaml').is_file():
            return candidate
    raise FileNotFoundError('rubberfric_ros config folder not found (set RUBBERFRIC_CONFIG)')


@functools.lru_cache(maxsize=None)
def load_presets(kind: str) -> dict:
    """Return every preset of ``kind`` ('material', 'tire', 'viscoelastic', 'surface')."""
    if kind not in PRESET_FILES:
        raise ValueError(f'unknown preset kind {kind!r}; known: {", ".join(PRESET_FILES)}')
    path = config_dir() / PRESET_FILES[kind]
    with open(path, encoding='utf-8') as handle:
        data = yaml.safe_load(handle) or {}
    if not isinstance(data, dict):
        raise ValueError(f'{path}: expected a mapping of preset names')
    return data


def preset(kind: str, name: str) -> dict:
    """Return a copy of one preset; unknown names raise ``ValueError`` listing the known ones."""
    presets = load_presets(kind)
    if name not in presets:
        raise ValueError(f'unknown {kind} {name!r}; known: {", ".join(sorted(presets))}')
    return dict(presets[name])
