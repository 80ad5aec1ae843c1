"""Extrapolation notes a chapter glues reach ``tbal rerun`` (tbal.booktools.glued)."""

from __future__ import annotations

import IPython.core.formatters
import pytest

from tbal.booktools.glued import extrapolation_notes, glued_text


def glue_output(name: str, value: object) -> dict:
    """A code-cell output as myst-nb's ``glue(name, value, display=False)`` records it."""
    bundle, metadata = IPython.core.formatters.format_display_data(value)
    metadata["scrapbook"] = {"name": name, "mime_prefix": "application/papermill.record/"}
    return {"output_type": "display_data", "metadata": metadata,
            "data": {"application/papermill.record/" + k: v for k, v in bundle.items()}}


def notebook(*outputs: dict) -> dict:
    return {"cells": [{"cell_type": "markdown", "source": "x"},
                      {"cell_type": "code", "source": "", "outputs": list(outputs)}]}


def test_a_fast_spin_rate_glues_the_models_note():
    from tbal.chapters import r4_highalt
    from tbal.decks import loading

    system = loading.load("r4_lacate").build()
    notes = r4_highalt.derivation.turning_response(system, 1, spin_rate=0.2).extrapolation
    nb = notebook(glue_output("r4gr_spin_rate", 0.2), glue_output("r4gr_extrapolation", notes))
    found = extrapolation_notes(nb)
    assert found == list(notes) and len(found) == 1 and "0.2 rad/s" in found[0]
    assert glued_text(nb)["r4gr_spin_rate"] == "0.2"


def test_a_slow_spin_rate_has_no_note():
    from tbal.chapters import r4_highalt
    from tbal.decks import loading

    system = loading.load("r4_lacate").build()
    notes = r4_highalt.derivation.turning_response(system, 1, spin_rate=0.01).extrapolation
    assert extrapolation_notes(notebook(glue_output("r4gr_extrapolation", notes))) == []


def test_long_notes_from_several_glues_are_read_once_each():
    long = tuple(f"note {i} " + "x" * 90 for i in range(4))  # IPython wraps the repr
    nb = notebook(glue_output("a_extrapolation", long), glue_output("b_extrapolation", long[0]),
                  glue_output("c_other", ("not a note",)))
    assert extrapolation_notes(nb) == list(long)


def test_a_glue_that_is_not_text_is_an_error():
    with pytest.raises(ValueError, match="a_extrapolation"):
        extrapolation_notes(notebook(glue_output("a_extrapolation", (1.0, 2.0))))
