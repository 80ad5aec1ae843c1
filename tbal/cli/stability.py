"""Stability commands: ``tbal stability``, a system's stability map against wind speed.

The system comes from a deck through :func:`design_from_case` (the one step from a deck to a
:class:`tbal.tethered.builder.BalloonDesign`; a new deck kind is one more entry of
:data:`DESIGN_KINDS`), is built from its geometry (:func:`tbal.tethered.builder.build`) and
mapped (:func:`tbal.tethered.stability_map.stability_map`).  ``tbal size --dynamics`` uses
:func:`dynamics_columns`.  Every result rests on estimated inputs (masses, aerodynamic
coefficients and rate derivatives, the confluence point): their names go to stderr as
``note: estimated inputs: ...``.

pandas and the physics modules are imported only when the command runs.
"""

from __future__ import annotations

import argparse
import sys
from typing import IO, TYPE_CHECKING, Any, Callable

from .caps import add_max_points, check_sweep, max_points
from .options import add_case_options, add_command, case_from_args, check_flag
from .output import emit

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

    from ..decks.loading import Case
    from ..tethered.builder import BalloonDesign, BuiltBalloon

__all__ = ["DESIGN_KINDS", "COLUMNS", "DEFAULT_WINDS", "BAND_COLUMNS", "add_commands",
           "design_from_case", "stability_frame", "estimated_note", "dynamics_columns"]

#: the columns of ``tbal stability``, in order: the mode columns are the least-damped
#: resolved mode's (:mod:`tbal.tethered.resolved_modes`), ``stable`` takes every root.
COLUMNS = ("wind_kt", "motion", "natural_frequency_rad_s", "damping_ratio", "time_to_half_s",
           "stable", "downwind_ft", "altitude_ft", "tension_lb")
#: winds of a map when ``--wind-kt`` is not given (1 kt to the survival wind).
DEFAULT_WINDS: int = 20
#: what ``--band`` adds.
BAND_COLUMNS = ("damping_ratio_min", "damping_ratio_max", "max_real_min_1_s", "max_real_max_1_s",
                "band_verdict")


def _r1_design(case: Case, set_fields: bool) -> BalloonDesign:
    from ..tethered.r1_geometry import r1_system_design, r1_system_names

    name = f"r1_{case.name}"
    if not set_fields and name in r1_system_names():
        return r1_system_design(name)               # R1's printed system, with its provenance
    return r1_system_design(case.build())


#: deck kind → the function from its deck to a design.
DESIGN_KINDS: dict[str, Callable[[Any, bool], Any]] = {"r1_system": _r1_design}


def design_from_case(case: Case, set_fields: bool = False) -> BalloonDesign:
    """The tethered-balloon design a deck describes.

    Parameters
    ----------
    case : tbal.decks.loading.Case
        A deck of a kind in :data:`DESIGN_KINDS`.
    set_fields : bool
        Whether fields were changed from the bundled deck (``--set``).

    Returns
    -------
    BalloonDesign
    """
    if case.kind not in DESIGN_KINDS:
        raise ValueError(f"--case {case.path} is a {case.kind} deck; this command takes "
                         f"{' or '.join(DESIGN_KINDS)}")
    return DESIGN_KINDS[case.kind](case, set_fields)


def estimated_note(built: BuiltBalloon) -> str:
    """The system fields whose values were estimated, as one line.

    Parameters
    ----------
    built : BuiltBalloon

    Returns
    -------
    str
    """
    est = [e.field for e in built.provenance.entries if e.source == "estimated"]
    return (f"{len(est)} of {len(built.provenance.entries)} system inputs ({', '.join(est)}); "
            f"confluence point by {built.confluence_method}; the verdicts depend on them "
            "(tbal stability --band shows how far)")


def _reference_altitude(built: BuiltBalloon) -> float | None:
    d = built.design
    return None if d is None or d.design_altitude_ft is None else float(d.design_altitude_ft)


def stability_frame(built: BuiltBalloon, winds_kt, band: bool = False, *,
                    max_winds: int | None = None,
                    on_wind: Callable[[], object] | None = None) -> pd.DataFrame:
    """One row per wind and motion: the least-damped resolved mode, the verdict and the equilibrium.

    Parameters
    ----------
    built : BuiltBalloon
    winds_kt : sequence of float or None
        Winds at the design altitude, kt; :data:`DEFAULT_WINDS` from 1 kt to the survival
        wind if None.
    band : bool
        Add the band's edges (:func:`tbal.tethered.stability_map.stability_band`).
    max_winds : int, optional
        Cap on the winds (:data:`tbal.tethered.stability_map.MAX_WINDS` by default).
    on_wind : callable, optional
        Called after each wind of each map is solved (a progress bar's ``update``).

    Returns
    -------
    pandas.DataFrame
        :data:`COLUMNS` (and :data:`BAND_COLUMNS`), and ``reason`` where a wind has no
        equilibrium.
    """
    from ..tethered import stability_map as sm
    from ..tethered.stability_band import stability_band

    h = _reference_altitude(built)
    kw = dict(reference_altitude_ft=h, n_winds=DEFAULT_WINDS, on_wind=on_wind,
              max_winds=sm.MAX_WINDS if max_winds is None else int(max_winds))
    whole = stability_band(built, winds_kt, **kw) if band else None
    m = whole.nominal if whole is not None else sm.stability_map(built.system, winds_kt, **kw)
    df = m.to_frame()
    out = df[list(COLUMNS)].copy()
    if whole is not None:
        b = whole.to_frame()
        out[list(BAND_COLUMNS[:-1])] = b[list(BAND_COLUMNS[:-1])].to_numpy()
        out["band_verdict"] = b["verdict"].to_numpy()
    if df["reason"].astype(bool).any():
        out["reason"] = df["reason"]
    return out


def dynamics_columns(summary) -> dict[str, object]:
    """A sized system's verdicts at its operational and survival winds (``size --dynamics``).

    Parameters
    ----------
    summary : tbal.sizing.SystemSummary
        The sized system.

    Returns
    -------
    dict
        ``operational_wind_kt``, ``survival_wind_kt`` and per wind and motion the verdict
        (``stable``, ``unstable`` or ``no equilibrium``) and the least-damped resolved mode's
        damping ratio;
        ``dynamics_note`` holds a reason the system could not be built, and ``_built`` the
        built system (for the estimated-inputs note).
    """
    from ..tethered import stability_map as sm
    from ..tethered.builder import build
    from ..wind import SURVIVAL_FACTOR
    from ..tethered.r1_geometry import r1_system_design

    try:
        built = build(r1_system_design(summary))
        h = _reference_altitude(built)
        v = float(built.system.wind(h)) / _knot()
        m = sm.stability_map(built.system, (v, SURVIVAL_FACTOR * v), reference_altitude_ft=h)
    except ValueError as exc:
        return {"dynamics_note": str(exc).splitlines()[0], "_built": None}
    out: dict[str, object] = {"operational_wind_kt": v, "survival_wind_kt": SURVIVAL_FACTOR * v}
    for tag, p in zip(("operational", "survival"), m.points):
        for motion in sm.MOTIONS:
            r = getattr(p, motion)
            out[f"{motion}_{tag}"] = ("no equilibrium" if r is None
                                      else "stable" if r.stable else "unstable")
            out[f"{motion}_{tag}_damping_ratio"] = float("nan") if r is None else r.damping_ratio
    out["dynamics_note"] = "; ".join(dict.fromkeys(p.reason for p in m.points if p.reason))
    out["_built"] = built
    return out


def _knot() -> float:
    from ..units import KNOT_FPS

    return KNOT_FPS


def _cmd_stability(args: argparse.Namespace, out: IO[str]) -> int:
    from ..booktools.progress import progress
    from ..tethered.builder import build
    from ..tethered.stability_band import BAND_MAPS

    case = case_from_args(args, tuple(DESIGN_KINDS))
    winds = None
    if args.wind_kt is not None:
        winds = tuple(check_flag(w, "--wind-kt", 0.0, unit="kt") for w in args.wind_kt)
    n = check_sweep(args, (("--wind-kt", DEFAULT_WINDS if winds is None else len(winds)),),
                    noun="winds")
    built = build(design_from_case(case, bool(args.set)))
    with progress(total=n * (BAND_MAPS if args.band else 1), desc="stability map",
                  unit="wind") as bar:
        frame = stability_frame(built, winds, band=args.band, max_winds=max_points(args),
                                on_wind=bar.update)
    emit(frame, args.format, out)
    print(f"tbal stability: note: estimated inputs: {estimated_note(built)}", file=sys.stderr)
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``stability``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub, "stability",
        "stability map: equilibrium, least-damped resolved longitudinal and lateral modes and "
        "verdicts (every root) against wind",
        "tbal stability --case r1_bj_46k_nolaro --wind-kt 10 20 31\n"
        "tbal stability --case r1_gac1649_80k_nolaro --wind-kt 40 --band --format csv",
        _cmd_stability,
    )
    add_case_options(p, tuple(DESIGN_KINDS))
    p.add_argument("--wind-kt", type=float, nargs="+",
                   help="winds at the design altitude, kt (the deck's wind profile scaled); "
                   "default 20 winds from 1 kt to the survival wind")
    add_max_points(p, "winds")
    p.add_argument("--band", action="store_true",
                   help="add the band over the estimated inputs (rate damping 0.5-2x, "
                   "confluence point +-0.05 hull lengths, fin lift 0.7-1.3x)")
