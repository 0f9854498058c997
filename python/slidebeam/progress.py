"""Progress of a run from Python: `progress=True` shows a bar (tqdm when it is installed,
else a line on stderr), a callable is called with the latest row as a dict {column: value}
at most every 0.1 s and may stop the run by returning False (the rows so far are kept and
the table says where it stopped)."""
from __future__ import annotations

import sys
import time
from typing import Callable, Optional, Tuple, Union

from ._core import InputError
from ._toml import loads

Progress = Union[None, bool, Callable[[dict], Optional[bool]]]


def span_of(case_text: str) -> Tuple[str, float, float]:
    """(column, start, end) the run advances along: t over [t_start, t_end] for dynamic,
    sliding and Galerkin cases, the load factor over [0, load_factor] for statics."""
    try:
        case = loads(case_text)
    except Exception:  # noqa: BLE001 - the native parser reports bad text; the bar then shows rows only
        return "t", 0.0, float("nan")
    an = case.get("analysis", {})
    if an.get("type", "dynamic" if ("sliding" in case or "galerkin" in case) else "static") == "static":
        return "load_factor", 0.0, float(an.get("load_factor", 1.0))
    return "t", float(an.get("t_start", 0.0)), float(an.get("t_end", float("nan")))


class _Bar:
    """The built-in display: tqdm if installed, else a line rewritten on stderr."""

    def __init__(self, column: str, start: float, end: float):
        self.column, self.start, self.end = column, start, end
        self.t0 = time.monotonic()
        self.last = start
        try:
            from tqdm import tqdm  # optional
            self.bar = tqdm(total=100.0, unit="%", bar_format="{l_bar}{bar}| {n:.1f}/100 % [{elapsed}<{remaining}]",
                            desc=f"{column} {start:g} -> {end:g}")
        except ImportError:
            self.bar = None

    def fraction(self, x: float) -> float:
        span = self.end - self.start
        return min(max((x - self.start) / span, 0.0), 1.0) if span == span and span != 0 else 0.0

    def __call__(self, row: dict) -> None:
        x = row.get(self.column, self.last)
        self.last = x
        f = 100.0 * self.fraction(x)
        if self.bar is not None:
            self.bar.n = f
            self.bar.refresh()
        else:
            sys.stderr.write(f"\r{self.column} = {x:.6g} of {self.end:g} ({f:5.1f} %), {time.monotonic() - self.t0:.1f} s")
            sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        else:
            sys.stderr.write("\n")
            sys.stderr.flush()


def observer(progress: Progress, case_text: str):
    """(the callable the native run calls or None, a function to call when the run ends)."""
    if progress is None or progress is False:
        return None, lambda: None
    if progress is True:
        bar = _Bar(*span_of(case_text))
        return bar, bar.close
    if not callable(progress):
        raise InputError(f"progress: must be None, True/False or a callable f(row), got {progress!r}")
    return progress, lambda: None


def stopped_message(table, column: str) -> str:
    """The message of a table whose run the progress callable stopped."""
    where = f" at {column} = {table[column][-1]:.10g}" if len(table) and column in table.columns else ""
    return f"stopped by the progress callback{where}; {len(table)} rows kept"
