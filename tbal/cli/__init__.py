"""Command line: ``python -m tbal COMMAND ...`` (also installed as ``tbal``).

Every command prints a readable table by default and takes
``--format csv`` or ``--format json`` for scripts.  ``tbal COMMAND --help``
shows each command's options with an example.  Bad input (an altitude outside
the atmosphere model, a case file with a wrong field, an unknown chapter
parameter) ends the command with exit status 2 and a one-line message naming
what is wrong: the flag as typed (``--step-ft must lie in (0, inf) ft; got 0
ft``), or the file and field of a deck.  The same single error path
(:func:`tbal.cli.entry.main`) turns a failure to write ``-o`` or standard
output, a deck that is not UTF-8 and a numerical failure in numpy or scipy
into such a line; no command prints a traceback.  Sweeps are capped before
anything is allocated (``--max-points``, :mod:`tbal.cli.caps`), long ones show a
progress bar on an interactive stderr, and deck fields the command does not
use are named in a warning.  ``--format json`` writes numbers as JSON numbers,
in one shape per command (README, "Output formats").

Modules:

* :mod:`tbal.cli.entry` — the entry point :func:`main` and :func:`build_parser`;
* :mod:`tbal.cli.output` — the shared output formats (:func:`emit`, :func:`emit_sections`);
* :mod:`tbal.cli.options` — registering a command, and the ``--case``/``--set`` deck options;
* :mod:`tbal.cli.caps` — ``--max-points`` of every sweep and the memory budget of its output;
* :mod:`tbal.cli.flags` — which options a command line gives: a repeated option or one that
  does not apply is refused, never silently dropped;
* one module per command family: :mod:`tbal.cli.data` (``atmosphere``,
  ``scorecard``, ``cases``), :mod:`tbal.cli.cable` (R1: ``cable``),
  :mod:`tbal.cli.design` (R1: ``weight``, ``system``, ``size``), :mod:`tbal.cli.dynamics` (``modes``),
  :mod:`tbal.cli.stability` (``stability``), :mod:`tbal.cli.rerun` (``rerun``).

No module of this package imports numpy, pandas or the physics at import
time: each command imports what it needs when it runs, so ``tbal --help``
starts fast.
"""

from __future__ import annotations

from .data import atmosphere_table
from .cable import cable_inputs
from .design import system_frame
from .dynamics import modes_frame
from .entry import build_parser, main
from .options import add_case_options, add_command, case_from_args
from .output import FORMATS, emit, emit_sections

__all__ = [
    "FORMATS",
    "add_case_options",
    "add_command",
    "atmosphere_table",
    "build_parser",
    "cable_inputs",
    "case_from_args",
    "emit",
    "emit_sections",
    "main",
    "modes_frame",
    "system_frame",
]
