"""granudrag_tools: the Python side of granudrag: the sweeps, the figures and the
validation tables, reading what the granudrag binary writes.

    physics      the formulas the tools share (N from phi, the normaliser, the model laws,
                 the yield criterion, the steady V of a track): written once, checked
                 against the C++ by tests/test_physics.py
    files        reading run, analysis and drag-table files and the JSON summary
    plotting     matplotlib set-up, the figures' command line, an atomic save
    measured     the cost constants measured on real hardware, with their sources
    sweeps       the sweep files of runs/sweeps/: expansion, cost estimate (runs/Snakefile)
    plots.*      one figure each: python/run plots.NAME INPUT... -o FIG.png
    validation.* the validation studies and the reports' tables (docs/validation)

Run a tool with `python/run MODULE ARGS...` from the repository (it picks the
interpreter that has numpy, h5py and matplotlib: GRANUDRAG_PYTHON, default
/usr/bin/python3), or install the package (`pip install ./python`) and use
`python3 -m granudrag_tools.MODULE`.
"""
