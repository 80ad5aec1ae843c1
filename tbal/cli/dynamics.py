"""Dynamics commands: ``tbal modes``, the natural modes of R3's tethered balloon or R4's balloon train.

pandas and the physics modules are imported only when the command runs.
"""

from __future__ import annotations

import argparse
from typing import IO, TYPE_CHECKING, Sequence

from .options import add_case_options, add_command, case_from_args
from .output import emit

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

    from ..cases import Case

__all__ = ["add_commands", "modes_frame"]

_KINDS = ("r3_flight_test", "r4_linked_balloon")
_R3_SUMMARY = ["real", "imag", "natural_frequency", "damped_frequency", "damping_ratio",
               "time_to_half", "label"]
_R4_SUMMARY = ["frequency_rad_s", "period_s"]


def modes_frame(case: Case, planes: Sequence[int] = (1, 2, 3),
                motions: Sequence[str] = ("longitudinal", "lateral"),
                shapes: bool = False) -> pd.DataFrame:
    """The modes of a deck's system, one row per root (R3) or mode (R4).

    Parameters
    ----------
    case : tbal.cases.Case
        An ``r3_flight_test`` or ``r4_linked_balloon`` deck.
    planes : sequence of int
        R4 planes (1, 2: pendulation; 3: bounce and spin).
    motions : sequence of str
        R3 motions, ``"longitudinal"`` and/or ``"lateral"``.
    shapes : bool
        Include the mode-shape columns.

    Returns
    -------
    pandas.DataFrame
        R3: ``motion, root`` and the root's real and imaginary parts (1/s),
        natural and damped frequency (rad/s), damping ratio, time to half or
        double amplitude (s) and label; R4: ``plane, mode``, frequency (rad/s)
        and period (s); mode shapes when asked.
    """
    import pandas as pd

    system = case.build()
    frames = []
    if case.kind == "r3_flight_test":
        from .. import tethered

        for motion in motions:
            model = tethered.longitudinal(system) if motion == "longitudinal" else tethered.lateral(system)
            df = model.modes().reset_index()
            cols = ["root"] + (list(df.columns.drop("root")) if shapes else _R3_SUMMARY)
            frames.append(df[cols].assign(motion=motion))
        lead = ["motion"]
    else:
        for plane in planes:
            df = system.modal_analysis(plane).reset_index()
            cols = ["mode"] + (list(df.columns.drop("mode")) if shapes else _R4_SUMMARY)
            frames.append(df[cols].assign(plane=plane))
        lead = ["plane"]
    out = pd.concat(frames, ignore_index=True)
    return out[lead + [c for c in out.columns if c not in lead]]


def _cmd_modes(args: argparse.Namespace, out: IO[str]) -> int:
    case = case_from_args(args, _KINDS)
    motions = args.motion or ("longitudinal", "lateral")
    planes = args.plane or (1, 2, 3)
    emit(modes_frame(case, planes, motions, args.shapes), args.format, out)
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``modes``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub, "modes",
        "natural modes: R3 stability roots (longitudinal, lateral) or R4 modal analysis (Table 2)",
        "tbal modes --case r3_run3 --motion longitudinal\n"
        "tbal modes --case r4_lacate --plane 1 --shapes\n"
        "tbal modes --case r4_lacate --set system.m3=20 --format csv",
        _cmd_modes,
    )
    add_case_options(p, _KINDS)
    p.add_argument("--plane", type=int, nargs="+", choices=(1, 2, 3),
                   help="R4 planes (default all)")
    p.add_argument("--motion", nargs="+", choices=("longitudinal", "lateral"),
                   help="R3 motions (default both)")
    p.add_argument("--shapes", action="store_true", help="include the mode shapes")
