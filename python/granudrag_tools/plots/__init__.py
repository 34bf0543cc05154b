"""The figures: one module per kind, each `python/run plots.NAME INPUT... -o FIG.png`."""
