"""What the book, chapter reruns and the command line's long sweeps use (front-end layer).

* :mod:`tbal.booktools.tables` — the chapters' shared table helpers (side-by-side
  published/computed tables, gap summaries, scorecard views);
* :mod:`tbal.booktools.coverage` — a chapter's "not reproduced" box and the coverage table;
* :mod:`tbal.booktools.longlists` — the long lists (scorecard, errata, calibrations) as
  interactive tables (itables, offline) with every row in the page;
* :mod:`tbal.booktools.downloads` — the long lists as CSV files, written by the book's build;
* :mod:`tbal.booktools.rerun` — rerunning a chapter with new parameters (papermill);
* :mod:`tbal.booktools.chapter_inputs` — the chapters and their ``parameters`` cells;
* :mod:`tbal.booktools.rerun_output` — exclusive, atomic rerun outputs;
* :mod:`tbal.booktools.standalone` — a standalone HTML page of an executed chapter;
* :mod:`tbal.booktools.progress` — progress bars only when interactive;
* :mod:`tbal.booktools.sphinxext` — the small Sphinx extension of the book build.
"""

__all__: list[str] = []
