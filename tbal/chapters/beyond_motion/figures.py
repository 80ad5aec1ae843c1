"""Figures of the "Beyond the reports" chapters, each returned as a matplotlib Figure.

They plot what :mod:`tbal.chapters.beyond_motion.cases` computes: the response of one R1
system per shape to changes of its wind (:func:`speed_change_figure`,
:func:`direction_change_figure`).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

from ...tethered.wind_response import WindResponse

__all__ = ["speed_change_figure", "direction_change_figure"]

_STYLES = {"step": "-", "ramp": "--"}


def _ratio(r: WindResponse):
    return r.confluence_tension_lb / r.allowable_tension_lb


def _legend(ax, labels: list[str], kinds: dict[str, str]) -> None:
    handles = [Line2D([], [], color=f"C{i}", label=lab) for i, lab in enumerate(labels)]
    handles += [Line2D([], [], color="0.3", ls=_STYLES[k], label=text) for k, text in kinds.items()]
    ax.legend(handles=handles, fontsize=7, loc="best")


def _panels(responses: dict[tuple[str, str], WindResponse], events: dict[str, str], series,
            ylabels: tuple[str, ...], figsize=(12.0, 3.8)) -> tuple[plt.Figure, list]:
    fig, axes = plt.subplots(1, len(series), figsize=figsize)
    labels = list(dict.fromkeys(label for label, _ in responses))
    for (label, event), r in responses.items():
        if event not in events:
            continue
        colour = f"C{labels.index(label)}"
        for ax, get in zip(axes, series):
            ax.plot(r.t_s, get(r), color=colour, ls=_STYLES[events[event]], lw=1.2)
    for ax, lab in zip(axes, ylabels):
        ax.set(xlabel="time (s)", ylabel=lab)
    _legend(axes[0], labels, {kind: event for event, kind in events.items()})
    return fig, axes


def speed_change_figure(responses: dict[tuple[str, str], WindResponse]) -> plt.Figure:
    """Confluence-point excursion, height change and tension after the speed step and ramp.

    Parameters
    ----------
    responses : dict
        ``(shape label, event)`` -> response, with events ``"speed step"`` and
        ``"speed ramp"`` (:func:`tbal.chapters.beyond_motion.cases.wind_shift_responses`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _panels(
        responses, {"speed step": "step", "speed ramp": "ramp"},
        (lambda r: r.downwind_ft, lambda r: r.up_ft, _ratio),
        ("downwind excursion of C (ft)", "height change of C (ft)",
         "tension at C / (B.S. / SF)"))
    axes[2].axhline(1.0, color="k", lw=0.8)
    fig.tight_layout()
    return fig


def direction_change_figure(responses: dict[tuple[str, str], WindResponse]) -> plt.Figure:
    """Yaw from the wind, lateral excursion and tension after the direction step and ramp,
    until the yaw limit.

    Parameters
    ----------
    responses : dict
        ``(shape label, event)`` -> response, with events ``"direction step"`` and
        ``"direction ramp"``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _panels(
        responses, {"direction step": "step", "direction ramp": "ramp"},
        (lambda r: r.yaw_from_wind_deg, lambda r: r.lateral_ft, _ratio),
        ("yaw from the wind's direction (deg)", "lateral excursion of C (ft)",
         "tension at C / (B.S. / SF)"))
    limit = max(r.yaw_limit_deg for r in responses.values())
    for y in (limit, -limit):
        axes[0].axhline(y, color="k", lw=0.8, ls=":")
    axes[2].axhline(1.0, color="k", lw=0.8)
    fig.tight_layout()
    return fig
