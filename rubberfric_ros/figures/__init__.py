"""
Figures of the thesis, recomputed with matplotlib (Agg backend, no display needed).

Each module has ``make_all(outdir) -> list[Path]``: :mod:`.brush` for chapter 4 (rubber
elasticity and brush models); the friction figures of chapter 5 live in their own module.
"""
