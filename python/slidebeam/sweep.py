"""Parameter sweeps of case files through any concurrent.futures.Executor.

    from slidebeam.sweep import sweep
    res = sweep("tip-load", {"section.I": [0.08, 0.1], "mesh.elements": [8, 16]},
                outputs={"v": "final:tip_u2", "vmax": "max_abs:tip_u2"})
    res.rows          # [{"section.I": 0.08, "mesh.elements": 8, "v": ..., "vmax": ...}, ...]
    res.to_numpy()    # structured array; res.to_pandas() if pandas is installed

Each run is the same native case runner as `slidebeam run` (slidebeam._core.run_case_text);
overrides are dotted keys into the case's TOML ("section.E", "analysis.dt", "loads.0.force",
integer segments index arrays of tables). The default executor is a ProcessPoolExecutor
with max_workers=2; pass e.g. a dask.distributed LocalCluster(...).get_executor().
"""
from __future__ import annotations

import copy
import itertools
import os
from concurrent.futures import Executor, ProcessPoolExecutor
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from ._toml import dumps, loads
from .cases import _case_text
from .results import AnalysisError, Table, front_end, optional_module

OutputSpec = Union[str, Callable[[Table], Any]]
_REDUCERS = {
    "final": lambda x: float(x[-1]),
    "initial": lambda x: float(x[0]),
    "max": lambda x: float(np.max(x)),
    "min": lambda x: float(np.min(x)),
    "max_abs": lambda x: float(np.max(np.abs(x))),
    "mean": lambda x: float(np.mean(x)),
}


def case_text(case: Union[str, os.PathLike, dict]) -> tuple:
    """(TOML text, source name) of a case given as TOML text, a file path, a built-in
    example name or a dict."""
    if isinstance(case, dict):
        return dumps(case), "case"
    if isinstance(case, str) and ("\n" in case or "=" in case):
        return case, "case"
    return _case_text(case)


def apply_overrides(case: dict, overrides: Mapping[str, Any]) -> dict:
    """A deep copy of `case` with each dotted key set ("section.E", "loads.0.force").
    The parent table must exist; the C++ parser then validates the value and rejects
    unknown keys."""
    out = copy.deepcopy(case)
    for key, value in overrides.items():
        parts = str(key).split(".")
        node: Any = out
        for i, part in enumerate(parts[:-1]):
            where = ".".join(parts[: i + 1])
            if isinstance(node, list):
                if not part.isdigit() or int(part) >= len(node):
                    raise _core.InputError(f"{key}: '{where}' needs an index 0..{len(node) - 1}")
                node = node[int(part)]
            elif isinstance(node, dict):
                if part not in node:
                    raise _core.InputError(f"{key}: the case has no table '{where}' (tables: {', '.join(sorted(node))})")
                node = node[part]
            else:
                raise _core.InputError(f"{key}: '{where}' is a value, not a table")
        last = parts[-1]
        if isinstance(node, list):
            if not last.isdigit() or int(last) >= len(node):
                raise _core.InputError(f"{key}: index must be 0..{len(node) - 1}")
            node[int(last)] = value
        elif isinstance(node, dict):
            node[last] = value
        else:
            raise _core.InputError(f"{key}: cannot set a key inside a value")
    return out


def expand(parameters: Union[Mapping[str, Sequence[Any]], Sequence[Mapping[str, Any]]]) -> List[Dict[str, Any]]:
    """A dict of lists -> the cartesian product (first key varies slowest); a list of
    dicts -> itself."""
    if isinstance(parameters, Mapping):
        keys = list(parameters)
        values = []
        for k in keys:
            v = parameters[k]
            if isinstance(v, (str, bytes)) or not hasattr(v, "__iter__"):
                raise _core.InputError(f"sweep.parameters.{k}: needs a list of values, got {v!r}")
            values.append(list(v))
        return [dict(zip(keys, combo)) for combo in itertools.product(*values)]
    return [dict(p) for p in parameters]


def _run_text(text: str, source: str):
    # Module-level so that process pools can pickle it; returns plain data.
    columns, rows, completed, message, stopped, warned = _core.run_case_text(text, source)
    if stopped:  # Ctrl-C in this process: stop the sweep
        raise KeyboardInterrupt(message or "interrupted")
    if warned and not message:  # analysis.balance_check = "warn": the row records the violation
        message = "; ".join(warned)
    return list(columns), np.asarray(rows), bool(completed), str(message)


def _outputs(outputs) -> Dict[str, OutputSpec]:
    if outputs is None:
        return {}
    if isinstance(outputs, str) or callable(outputs):
        outputs = [outputs]
    if isinstance(outputs, Mapping):
        return dict(outputs)
    out = {}
    for o in outputs:
        if not isinstance(o, str):
            raise _core.InputError("sweep.outputs: a list may hold only 'reducer:column' strings; use a dict for callables")
        out[o] = o
    return out


def _summary(table: Table, outputs: Dict[str, OutputSpec]) -> Dict[str, Any]:
    if not outputs:  # the final row
        return {c: (float(table[c][-1]) if len(table) else float("nan")) for c in table.columns}
    res = {}
    for name, spec in outputs.items():
        if callable(spec):
            res[name] = spec(table)
            continue
        reducer, sep, column = str(spec).partition(":")
        if not sep:
            reducer, column = "final", reducer
        if reducer not in _REDUCERS:
            raise _core.InputError(f"sweep.outputs.{name}: unknown reducer '{reducer}'; choose {', '.join(_REDUCERS)}")
        res[name] = _REDUCERS[reducer](table[column]) if len(table) else float("nan")
    return res


class SweepResult:
    """One row per run: the parameters, then the outputs (and 'completed', 'message')."""

    def __init__(self, rows: List[Dict[str, Any]], parameter_names: List[str], tables: Optional[List[Table]] = None):
        self.rows = rows
        self.parameter_names = parameter_names
        self.tables = tables

    @property
    def columns(self) -> List[str]:
        cols: List[str] = []
        for r in self.rows:
            for k in r:
                if k not in cols:
                    cols.append(k)
        return cols

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, i):
        if isinstance(i, str):
            return np.asarray([r.get(i) for r in self.rows])
        return self.rows[i]

    def __iter__(self):
        return iter(self.rows)

    def __repr__(self) -> str:
        return f"SweepResult({len(self.rows)} runs, columns={self.columns})"

    def to_numpy(self) -> np.ndarray:
        """A structured array (float fields where every value is a number, else object)."""
        cols = self.columns
        dtype = []
        for c in cols:
            vals = [r.get(c) for r in self.rows]
            if all(isinstance(v, (bool, np.bool_)) for v in vals):
                dtype.append((c, bool))
                continue
            numeric = all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) for v in vals)
            dtype.append((c, float if numeric else object))
        arr = np.empty(len(self.rows), dtype=dtype)
        for i, r in enumerate(self.rows):
            arr[i] = tuple(r.get(c) for c in cols)
        return arr

    def to_pandas(self):
        """A pandas DataFrame (pandas must be installed)."""
        pd = optional_module("pandas", "SweepResult.to_pandas")
        return pd.DataFrame(self.rows, columns=self.columns)


@front_end(lambda message, case=None, parameters=(), *args, **kwargs: SweepResult([], [], []))
def sweep(case: Union[str, os.PathLike, dict], parameters, executor: Optional[Executor] = None,
          outputs: Union[None, str, Sequence[str], Mapping[str, OutputSpec]] = None, max_workers: int = 2,
          keep_tables: bool = False, errors: str = "raise") -> SweepResult:
    """Runs `case` (TOML text, path, example name or dict) once per parameter set.

    parameters: dict of lists (cartesian product) or list of dicts, dotted keys into the
    case. outputs: None (the final row, one entry per column), a list of "reducer:column"
    strings (reducers final, initial, max, min, max_abs, mean) or a dict name -> such a
    string or a callable(Table). executor: any concurrent.futures.Executor (it is not shut
    down); None: a ProcessPoolExecutor(max_workers). errors: "raise" (InputError of the
    first run with bad input; AnalysisError of the first failing run, whose `.partial` is
    the SweepResult of every run, the failing one's row completed=False and every table in
    `.tables`) or "record" (row with completed=False, the message and the outputs of the
    partial table where it has rows)."""
    if errors not in ("raise", "record"):
        raise _core.InputError(f"sweep.errors: '{errors}' is not allowed; choose 'raise' or 'record'")
    text, source = case_text(case)
    base = loads(text, source)
    sets = expand(parameters)
    if not sets:
        raise _core.InputError("sweep.parameters: no parameter sets")
    names: List[str] = []
    for s in sets:
        for k in s:
            if k not in names:
                names.append(k)
    texts = [dumps(apply_overrides(base, s)) for s in sets]
    outs = _outputs(outputs)
    own = executor is None
    ex = ProcessPoolExecutor(max_workers=max_workers) if own else executor
    try:
        futures = [ex.submit(_run_text, t, f"{source} [{i}]") for i, t in enumerate(texts)]
        results = []
        for i, fut in enumerate(futures):
            try:
                results.append(fut.result())
            except Exception as e:  # InputError and native errors of one run
                if errors == "raise":
                    raise
                results.append(([], np.zeros((0, 0)), False, f"{type(e).__name__}: {e}"))
    finally:
        if own:
            ex.shutdown(cancel_futures=True)
    rows, tables = [], []
    failed = None  # the first run that stopped early
    for i, (s, (columns, data, completed, message)) in enumerate(zip(sets, results)):
        table = Table(columns, data, completed, message, case_text=texts[i], source=f"{source} [{i}]") if columns else None
        if not completed and failed is None:
            failed = f"sweep run {dict(s)}: {message}"
        row = dict(s)
        if table is not None and len(table):
            row.update(_summary(table, outs))
        else:
            row.update({k: float("nan") for k in outs})
        row["completed"] = completed
        row["message"] = message
        rows.append(row)
        tables.append(table)
    if failed is not None and errors == "raise":
        raise AnalysisError(failed, SweepResult(rows, names, tables))
    return SweepResult(rows, names, tables if keep_tables else None)
