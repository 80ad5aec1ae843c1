"""The vocabulary of the audit: the row type and its registry, the inferred inputs, the coverage.

=====================================================  ==============================
what                                                   module
=====================================================  ==============================
``Comparison`` (one published number beside its       :mod:`.comparison`
computed value, with its basis) and ``register``
every input tbal infers from the reports               :mod:`.calibrations`
(lost equations, fitted constants, program settings)
what the book does with each item of the reports       :mod:`.coverage`
(``data/coverage/``)
what holds each transcribed number: scored, cross-     :mod:`.cells`
checked, shown only or used
the relations inside the reports between printed       :mod:`.crosschecks`
numbers (``data/crosschecks.csv``)
a result kept in a file between processes, keyed by     :mod:`.stored`
the hash of tbal's source (``$TBAL_CACHE``)
=====================================================  ==============================

:mod:`tbal.scorecard` runs the rows that :mod:`tbal.chapters` registers here.
"""

from . import calibrations, cells, comparison, coverage, crosschecks, stored

__all__ = ["calibrations", "cells", "comparison", "coverage", "crosschecks", "stored"]
