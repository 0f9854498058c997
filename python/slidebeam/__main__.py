"""The `slidebeam` console command: the same C++ CLI as the native executable, plus
`slidebeam plot` (a thin call into slidebeam.plot; the native CLI has no plotting)."""
import argparse
import os
import signal
import sys

from . import _core
from .plot import plot_history


def plot_main(argv) -> int:
    p = argparse.ArgumentParser(prog="slidebeam plot", description="Plot a column of one or more result CSV files against time.")
    p.add_argument("csv", nargs="+", help="CSV files written by 'slidebeam run'")
    p.add_argument("--column", default=None, help="column to plot (default: tip_deflection, else tip_u2)")
    p.add_argument("-o", "--output", default=None, help="image file (default: the first CSV with .png)")
    a = p.parse_args(argv)
    out = a.output or os.path.splitext(a.csv[0])[0] + ".png"
    try:
        plot_history(a.csv, column=a.column, path=out)
    except (OSError, KeyError, ValueError) as e:
        print(f"slidebeam plot: {e}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"slidebeam plot: needs matplotlib (pip install matplotlib): {e}", file=sys.stderr)
        return 2
    print(f"wrote {out}")
    return 0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] == "plot":
        return plot_main(argv[1:])
    if hasattr(signal, "SIGPIPE"):  # `slidebeam examples | head -1` ends quietly, as the native command does
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    return _core.cli_main(["slidebeam"] + argv)


if __name__ == "__main__":
    sys.exit(main())
