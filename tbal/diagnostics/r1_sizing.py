"""Diagnostics of the R1 §II, §VI and App. II chapters: the weight calibration evidence,
the Table II geometry side by side, and the smallest balloons of each shape.

Computed from tbal and R1's printed inputs (:mod:`tbal.r1_inputs`); the registered
rows are in :mod:`tbal.reproductions.r1_sizing`.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import pandas as pd

from .. import published, r1_inputs, shapes, sizing, weights

__all__ = ["table_ii_frames", "published_weights", "weight_calibration",
           "smallest_volumes"]

def table_ii_frames(names: Sequence[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """R1 Table II and tbal's geometry at 100,000 ft³ for some shapes.

    Parameters
    ----------
    names : sequence of str
        Shape keys.

    Returns
    -------
    tuple of pandas.DataFrame
        ``(published, computed)``: rows the Table II quantities that are
        printed (keys of :data:`tbal.r1_inputs.TABLE_II_FIELDS`; ft, ft² or ft³), columns the
        shape keys.
    """
    t2 = published.wide("R1", "II")
    quantities = [c for c in r1_inputs.TABLE_II_FIELDS if c in t2.columns]
    pub = t2.loc[list(names), quantities].astype(float).T
    comp = {}
    for name in names:
        g = shapes.get(name).geometry(100_000.0)
        comp[name] = pd.Series({q: float(getattr(g, r1_inputs.TABLE_II_FIELDS[q])) for q in quantities})
    return pub, pd.DataFrame(comp)[list(names)]


def published_weights() -> pd.DataFrame:
    """The twenty published balloon weights (Tables VII and XII) with their inputs.

    Returns
    -------
    pandas.DataFrame
        Columns ``source, row, shape, volume_ft3`` (ft³), ``altitude_ft`` (ft),
        ``payload_lb, published_lb`` (lb).
    """
    vii = r1_inputs.table_vii_cases().assign(source="VII")
    xii = r1_inputs.table_xii_cases().reset_index(names="row")
    xii["published_lb"] = [published.value("R1", "XII", k, "balloon_weight_lb") for k in xii["row"]]
    xii["source"] = "XII"
    cols = ["source", "row", "shape", "volume_ft3", "altitude_ft", "payload_lb", "published_lb"]
    return pd.concat([vii[cols], xii[cols]], ignore_index=True)


def _ratios(sel: pd.DataFrame, **kw) -> np.ndarray:
    return np.array([
        float(weights.balloon_weight(r["shape"], r.volume_ft3, r.payload_lb, r.altitude_ft,
                                     **kw).total_lb) / r.published_lb
        for _, r in sel.iterrows()])


def weight_calibration(operating_times_hr: Sequence[float] = (0.0, 72.0, 168.0, 240.0, 336.0,
                                                               480.0, 720.0)
                       ) -> dict[str, pd.DataFrame]:
    """Evidence for the two calibrated weight inputs and the ballonet reading.

    Parameters
    ----------
    operating_times_hr : sequence of float
        Operating times tried for the shapes with a battery, h.

    Returns
    -------
    dict of pandas.DataFrame
        ``"operating_time"``: RMS and mean log error of the Vee and GAC 1649
        weights against t; ``"bj_pressurization"``: RMS error of the BJ weights
        for each pressurisation reading, with and without the ballonet
        temperature margin; ``"cases"``: every published weight next to the
        adopted model (lb).
    """
    pw = published_weights()
    batt = pw[pw["shape"] != "bj"]
    t_rows = []
    for t in operating_times_hr:
        lr = np.log(_ratios(batt, operating_time_hr=float(t)))
        t_rows.append((float(t), float(np.sqrt(np.mean(lr**2))), float(np.mean(lr))))
    bj = pw[pw["shape"] == "bj"]
    p_rows = []
    for margin in (True, False):
        for press in ("blower", "ram", "none"):
            lr = np.log(_ratios(bj, pressurization=press, ballonet_temperature_margin=margin))
            p_rows.append((press, margin, float(np.sqrt(np.mean(lr**2))),
                           float(np.exp(lr.min()) - 1), float(np.exp(lr.max()) - 1)))
    cases = pw.copy()
    cases["computed_lb"] = [float(weights.balloon_weight(r["shape"], r.volume_ft3, r.payload_lb,
                                                         r.altitude_ft).total_lb)
                            for _, r in pw.iterrows()]
    cases["error"] = cases["computed_lb"] / cases["published_lb"] - 1
    return {
        "operating_time": pd.DataFrame(t_rows, columns=["operating_time_hr", "rms_log_error",
                                                        "mean_log_error"]),
        "bj_pressurization": pd.DataFrame(p_rows, columns=[
            "pressurization", "ballonet_temperature_margin", "rms_log_error", "min_error",
            "max_error"]),
        "cases": cases,
    }


def smallest_volumes(altitude_ft: float, payload_lb: float, tether_kind: str,
                     excess_buoyancy: float) -> pd.DataFrame:
    """Smallest hull of each shape that floats its tether, with and without excess buoyancy.

    Parameters
    ----------
    altitude_ft : float
        Design altitude, ft.
    payload_lb : float
        Payload, lb.
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    excess_buoyancy : float
        Free lift asked of the second column, fraction of the weight lifted.

    Returns
    -------
    pandas.DataFrame
        Index shape key; columns ``no_excess_ft3`` and ``excess_ft3`` (ft³;
        NaN where :func:`tbal.sizing.minimum_static_volume` finds no solution).
    """
    out = {}
    for name in shapes.names():
        row = []
        for ex in (0.0, excess_buoyancy):
            try:
                row.append(sizing.minimum_static_volume(name, altitude_ft, payload_lb, tether_kind,
                                                        excess_buoyancy=ex))
            except ValueError:
                row.append(np.nan)
        out[name] = row
    return pd.DataFrame.from_dict(out, orient="index", columns=["no_excess_ft3", "excess_ft3"])
