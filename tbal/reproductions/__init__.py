"""Registered reproductions: one module per chapter, imported by :mod:`tbal.scorecard`."""
