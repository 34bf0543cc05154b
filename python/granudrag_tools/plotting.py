"""granudrag_tools.plotting: what the figure tools share: matplotlib's Agg backend, the
command line every figure takes (INPUT... -o PNG [--title T]), axis labels and an
atomic save (a half-written PNG never replaces a good one).
"""
from __future__ import annotations

import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import files  # noqa: E402

__all__ = ["plt", "save", "label_F", "standard_cli", "drag_axes"]


def label_F(F: float) -> str:
    if F == 0:
        return "0"
    e = math.floor(math.log10(abs(F)))
    m = F / 10**e
    if -2 <= e <= 0:
        return f"{F:g}"
    return f"{m:g}\\times10^{{{e}}}" if abs(m - 1) > 1e-9 else f"10^{{{e}}}"


def save(fig, out: str) -> None:
    d = os.path.dirname(os.path.abspath(out))
    os.makedirs(d, exist_ok=True)
    tmp = f"{out}.tmp{os.getpid()}.png"
    fig.savefig(tmp, dpi=150, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, out)
    print(f"wrote {out}")


def standard_cli(draw, doc: str, extra=None, inputs_help: str | None = None, argv=None) -> None:
    """The command line every figure tool shares: INPUT... -o PNG [--title T], plus the
    options `extra(parser)` adds."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+", help=inputs_help)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title")
    if extra:
        extra(ap)
    args = ap.parse_args(argv)
    files.main(lambda: draw(args))


def drag_axes(ax) -> None:
    """Log-log axes of the normalised drag against V (Figs. 2, 3, 7)."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("$V$  [$d\\sqrt{k/m}$]")
    ax.set_ylabel("$F_{\\rm drag} / \\{m_r (D+d)^2 \\varphi\\}$  [$k/d$]")
