"""Phrases of the "Beyond the reports" chapters whose words depend on a computed result.

Every verdict these texts state (which systems, whether a tension stays within its rating,
how many runs diverged) is decided by an argument, filled where the chapter computes it; no
number about a result is typed here.
"""

from __future__ import annotations

from typing import Sequence

__all__ = ["SHAPE_NAMES", "count_word", "systems_phrase", "rating_phrase", "runs_phrase"]

#: how the chapters name R1's shapes.
SHAPE_NAMES: dict[str, str] = {"bj": "BJ", "vee": "Vee", "gac1649_thin": "GAC 1649",
                               "gac1649_thick": "GAC 1649 thick-fin"}

_WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
          "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen")


def count_word(n: int) -> str:
    """A count in words up to sixteen, in figures beyond.

    Parameters
    ----------
    n : int
        The count (≥ 0).

    Returns
    -------
    str
    """
    if n < 0:
        raise ValueError(f"n must be a count (≥ 0), got {n}")
    return _WORDS[n] if n < len(_WORDS) else f"{n:d}"


def systems_phrase(names: Sequence[str], shapes: Sequence[str]) -> str:
    """Name a set of R1 systems: by their common shape when they share one.

    Parameters
    ----------
    names : sequence of str
        System names (``"gac1649_80k_nolaro"``).
    shapes : sequence of str
        Their shape keys, one per name (``"gac1649_thin"``).

    Returns
    -------
    str
        ``"the two GAC 1649 systems"``, ``"the BJ system bj_46k_nolaro"``, a list of names
        for mixed shapes, or ``"none of the systems"``.
    """
    names, shapes = list(names), list(shapes)
    if len(names) != len(shapes):
        raise ValueError("names and shapes must have one entry each per system")
    if not names:
        return "none of the systems"
    if len(set(shapes)) == 1:
        shape = SHAPE_NAMES.get(shapes[0], shapes[0])
        if len(names) == 1:
            return f"the {shape} system {names[0]}"
        return f"the {count_word(len(names))} {shape} systems"
    return "the systems " + ", ".join(names[:-1]) + " and " + names[-1]


def rating_phrase(ratio: float) -> str:
    """Whether a peak tension stays within the tether's rating (breaking strength ÷ SF).

    Parameters
    ----------
    ratio : float
        Peak tension over breaking strength ÷ safety factor.

    Returns
    -------
    str
    """
    if ratio <= 1.0:
        return f"stays within breaking strength ÷ safety factor (at most {100 * ratio:.0f} % of it)"
    return f"exceeds breaking strength ÷ safety factor (up to {100 * ratio:.0f} % of it)"


def runs_phrase(k: int, n: int) -> str:
    """How many of n runs did something: ``"all four"``, ``"three of the four"``, ``"none of the four"``.

    Parameters
    ----------
    k, n : int
        The count and the number of runs (0 ≤ k ≤ n).

    Returns
    -------
    str
    """
    if not 0 <= k <= n:
        raise ValueError(f"k must lie in [0, n] = [0, {n}], got {k}")
    if k == n:
        return f"all {count_word(n)}"
    if k == 0:
        return f"none of the {count_word(n)}"
    return f"{count_word(k)} of the {count_word(n)}"
