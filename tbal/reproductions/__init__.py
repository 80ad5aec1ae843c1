"""Registered reproductions: one module per chapter, imported by :mod:`tbal.scorecard`.

The modules register their comparisons with :func:`tbal.scorecard.register` and export
nothing else.
"""

__all__: list[str] = []
