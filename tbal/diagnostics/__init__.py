"""Chapter diagnostics: the computations behind each chapter's "where the computation and
the report differ" section (one module per chapter family, named like its reproductions).

They compute from tbal and the published tables; the registered scorecard rows live in
:mod:`tbal.reproductions` and the texts that explain a gap in :mod:`tbal.explanations`.
"""

__all__: list[str] = []
