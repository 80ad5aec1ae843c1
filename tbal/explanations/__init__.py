"""The prose attached to scorecard rows: why a row differs from the report.

One module per :mod:`tbal.reproductions` module, holding the explanation texts (plain
strings or ``str.format`` templates filled with computed numbers) that the rows carry, so
the row-building code stays short.
"""

__all__: list[str] = []
