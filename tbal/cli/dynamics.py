"""Dynamics commands: ``tbal modes``, the natural modes of a tethered balloon or R4's balloon train.

``tbal modes`` reads an ``r3_flight_test`` deck (R3's printed inputs), a ``tethered_balloon``
deck (any balloon from its geometry, :mod:`tbal.decks.tethered_balloon`), an ``r1_system``
deck (the R1 system on its operational cable, built from its geometry) or an ``r2_balloon``
deck (R2's balloon from its Table I geometry on the deck's tether), or an
``r4_linked_balloon`` deck.  For a balloon built from its geometry it notes on standard error
which inputs are estimated; ``--provenance`` prints where every input comes from.

pandas and the physics modules are imported only when the command runs.
"""

from __future__ import annotations

import argparse
import sys
from typing import IO, TYPE_CHECKING, Sequence

from .flags import refuse
from .options import add_case_options, add_command, case_from_args, warn_unused
from .output import emit

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

    from ..decks.loading import Case

__all__ = ["R3_UNITS", "R4_MODAL_UNUSED", "BUILT_KINDS", "add_commands", "built_balloon",
           "modes_frame", "static_notes"]

#: deck kinds whose balloon is built from its geometry (:func:`tbal.tethered.build`).
BUILT_KINDS = ("tethered_balloon", "r1_system", "r2_balloon")
_KINDS = ("r3_flight_test", "r4_linked_balloon") + BUILT_KINDS
_R3_SUMMARY = ["real", "imag", "natural_frequency", "damped_frequency", "damping_ratio",
               "time_to_half", "label"]
#: the R3 columns printed with their units (1/s, rad/s, s).
R3_UNITS = {"real": "real_1_s", "imag": "imag_rad_s", "natural_frequency": "natural_frequency_rad_s",
            "damped_frequency": "damped_frequency_rad_s", "time_to_half": "time_to_half_s"}
_R4_SUMMARY = ["frequency_rad_s", "period_s"]
#: fields of an R4 deck that do not enter the modal analysis (gust forcing, damping,
#: buoyancy and thermodynamics); tests/cli/test_cli.py checks the list by perturbing each field.
R4_MODAL_UNUSED = ("eps1", "eps2", "V_b", "D", "rho_a", "rho_h", "mu_a", "mu_h", "alpha",
                   "c1", "c2", "c3", "C1_0", "C2_0", "C3_0", "P0", "gamma_h")


def built_balloon(case: Case):
    """The balloon of a deck built from its geometry.

    Parameters
    ----------
    case : tbal.decks.loading.Case
        A deck of one of :data:`BUILT_KINDS`.

    Returns
    -------
    tbal.tethered.BuiltBalloon

    Raises
    ------
    ValueError
        For a deck of another kind, or one whose balloon cannot be built (naming the deck).
    """
    from ..decks import tethered_balloon as tb

    if case.kind not in BUILT_KINDS:
        raise ValueError(f"{case.path}: a {case.kind} deck is not built from its geometry")
    if case.kind == "tethered_balloon":
        return case.build()
    try:
        return (tb.r1_built if case.kind == "r1_system" else tb.r2_built)(case.values)
    except ValueError as exc:
        raise ValueError(f"{case.path}: {exc}") from None


def modes_frame(case: Case, planes: Sequence[int] = (1, 2, 3),
                motions: Sequence[str] = ("longitudinal", "lateral"),
                shapes: bool = False, system=None) -> pd.DataFrame:
    """The modes of a deck's system, one row per root (R3) or mode (R4).

    Parameters
    ----------
    case : tbal.decks.loading.Case
        An ``r3_flight_test``, ``r4_linked_balloon`` deck or one of :data:`BUILT_KINDS`.
    planes : sequence of int
        R4 planes (1, 2: pendulation; 3: bounce and spin).
    motions : sequence of str
        R3 motions, ``"longitudinal"`` and/or ``"lateral"``.
    shapes : bool
        Include the mode-shape columns.
    system : tbal.tethered.TetheredBalloon, optional
        The deck's system when already built.

    Returns
    -------
    pandas.DataFrame
        R3: ``motion, root`` and the root's real and imaginary parts
        (``real_1_s``, ``imag_rad_s``), natural and damped frequency (rad/s),
        damping ratio, time to half (or, for a growing root, double) amplitude
        (``time_to_half_s``) and label; R4: ``plane, mode``, frequency (rad/s)
        and period (s); mode shapes when asked.
    """
    import numpy as np
    import pandas as pd

    if system is None:
        system = built_balloon(case).system if case.kind in BUILT_KINDS else case.build()
    frames = []
    if case.kind != "r4_linked_balloon":
        from .. import tethered

        for motion in motions:
            try:
                model = (tethered.longitudinal(system) if motion == "longitudinal"
                         else tethered.lateral(system))
                df = model.modes().reset_index()
            except (ArithmeticError, RuntimeError, np.linalg.LinAlgError) as exc:
                raise ValueError(f"{case.path}: no {motion} modes: the equilibrium or its "
                                 f"linearization failed ({str(exc).splitlines()[0]})") from None
            cols = ["root"] + (list(df.columns.drop("root")) if shapes else _R3_SUMMARY)
            frames.append(df[cols].assign(motion=motion).rename(columns=R3_UNITS))
        lead = ["motion"]
    else:
        for plane in planes:
            df = system.modal_analysis(plane).reset_index()
            cols = ["mode"] + (list(df.columns.drop("mode")) if shapes else _R4_SUMMARY)
            frames.append(df[cols].assign(plane=plane))
        lead = ["plane"]
    out = pd.concat(frames, ignore_index=True)
    return out[lead + [c for c in out.columns if c not in lead]]


def _notes(case: Case, built) -> None:
    est = [e.field for e in built.provenance.entries if e.source == "estimated"]
    if est:
        print(f"tbal modes: note: estimated inputs: {', '.join(est)} (--provenance lists how)",
              file=sys.stderr)
    if case.kind == "r2_balloon":
        print("tbal modes: note: the deck's [mass] (R2 Table III) does not enter: masses and "
              "inertias are estimated from R2 Table I geometry", file=sys.stderr)


def static_notes(system, planes: Sequence[int]) -> list[str]:
    """What an R4 system's planes lose to coordinates without inertia, one line per plane.

    Parameters
    ----------
    system : tbal.highalt.LinkedBalloonSystem
    planes : sequence of int

    Returns
    -------
    list of str
        E.g. ``"plane 3 has 2 modes for its 4 coordinates: theta3_2, theta3_3 have no
        inertia and follow the others statically (no mode of their own)"``.
    """
    notes = []
    for plane in planes:
        res = system.modes(plane)
        if res.static:
            verb = "has" if len(res.static) == 1 else "have"
            notes.append(f"plane {plane} has {len(res.frequencies)} modes for its "
                         f"{len(res.coordinates)} coordinates: {', '.join(res.static)} {verb} "
                         "no inertia and follow the others statically (no mode of their own)")
    return notes


def _cmd_modes(args: argparse.Namespace, out: IO[str]) -> int:
    case = case_from_args(args, _KINDS)
    if args.provenance and case.kind not in BUILT_KINDS:
        raise ValueError(f"--provenance: a {case.kind} deck is not built from its geometry "
                         f"(decks of kind {', '.join(BUILT_KINDS)} are)")
    if case.kind == "r4_linked_balloon":
        refuse(args, ["motion"], f"an {case.kind} deck (it selects R3 motions; R4 modes are "
               "chosen with --plane)")
    else:
        refuse(args, ["plane"], f"a{'n' if case.kind[0] in 'aeiour' else ''} {case.kind} "
               "deck (it selects R4 planes; R3 modes are chosen with --motion)")
    if args.provenance:
        refuse(args, ["plane", "motion", "shapes"], "--provenance (it lists the inputs, not "
               "the modes)")
    system = None
    if case.kind in BUILT_KINDS:
        built = built_balloon(case)
        system = built.system
        _notes(case, built)
        if args.provenance:
            emit(built.provenance.to_frame().reset_index(), args.format, out)
            return 0
    if case.kind == "r4_linked_balloon":
        given = [item.partition("=")[0].strip() for item in args.set]
        warn_unused(args, case, [f"system.{f}" for f in R4_MODAL_UNUSED], "the modal analysis",
                    given)
    motions = args.motion or ("longitudinal", "lateral")
    planes = args.plane or (1, 2, 3)
    emit(modes_frame(case, planes, motions, args.shapes, system), args.format, out)
    if case.kind == "r4_linked_balloon":
        for note in static_notes(case.build(), planes):
            print(f"tbal modes: note: {note}", file=sys.stderr)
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
        "natural modes: stability roots of a tethered balloon (R3's equations; longitudinal, "
        "lateral) or R4 modal analysis (Table 2)",
        "tbal modes --case r3_run3 --motion longitudinal\n"
        "tbal modes --case r1_bj_46k_nolaro --set aero.rate_damping_scale=2\n"
        "tbal modes --case r2_balloon_7p64m --provenance\n"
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
    p.add_argument("--provenance", action="store_true",
                   help="print where each input of a balloon built from its geometry comes from "
                        "(printed, measured, estimated: by which method) instead of the modes")
