"""Saving and loading results: Table (run_case, SlidingBeam.run, sweeps), StaticResult and
DynamicResult to .npz (numpy, always available, no pickles) or .h5/.hdf5 (h5py, optional).

Every file holds the arrays of the result, its completed flag and message, the TOML text
of the case that produced it (Tables; "" for Model runs) and the slidebeam version that
wrote it, so a saved run says how to reproduce itself::

    table = sb.run_case("reverse-spaghetti")
    table.save("rs.npz")                     # or "rs.h5"
    back = sb.load("rs.npz")                 # a Table again: back.case_text, back.metadata
    sb.run_case(back.case())                 # the same run

Layout (format 1). npz: one array per entry, strings as 0-d unicode arrays; "kind" is
"Table", "StaticResult" or "DynamicResult". h5: root attributes kind, format,
slidebeam_version, completed, message, source; datasets case_text (string), and the
arrays (Table: "data" with attribute "columns", plus one dataset per column under
/columns for HDF5 browsers)."""
from __future__ import annotations

import os
from typing import Any, Dict, Union

import numpy as np

from . import _core
from ._version import __version__
from .results import DynamicResult, StaticResult, Table

FORMAT = 1
_ARRAYS = {
    "StaticResult": ("load_factor", "displacements", "iterations", "nodes"),
    "DynamicResult": ("t", "displacements", "velocities", "accelerations", "kinetic_energy", "strain_energy", "iterations",
                      "nodes"),
}
Result = Union[Table, StaticResult, DynamicResult]


def _format_of(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    if ext == ".npz":
        return "npz"
    if ext in (".h5", ".hdf5"):
        return "h5"
    raise _core.InputError(f"path: '{path}' needs the extension .npz or .h5 (.hdf5)")


def _h5py():
    try:
        import h5py  # optional dependency
    except ImportError:
        raise ImportError("saving or loading .h5 results needs h5py (pip install h5py); .npz needs only numpy") from None
    return h5py


def _contents(result: Result):
    """(kind, arrays, strings) of a result."""
    if isinstance(result, Table):
        arrays = {"data": result.data}
        strings = {"case_text": result.case_text, "source": result.source}
        return "Table", arrays, strings, list(result.columns)
    for kind, names in _ARRAYS.items():
        if type(result).__name__ == kind:
            arrays = {n: np.asarray(getattr(result, n)) for n in names if getattr(result, n) is not None}
            return kind, arrays, {"case_text": "", "source": ""}, None
    raise TypeError(f"result: cannot save a {type(result).__name__}; expected Table, StaticResult or DynamicResult")


def save(result: Result, path) -> str:
    """Writes `result` to `path` (.npz or .h5/.hdf5); returns the path."""
    path = os.fspath(path)
    fmt = _format_of(path)
    kind, arrays, strings, columns = _contents(result)
    meta = {"kind": kind, "format": FORMAT, "slidebeam_version": __version__, "completed": bool(result.completed),
            "message": str(result.message)}
    if fmt == "npz":
        out: Dict[str, Any] = {k: np.asarray(v) for k, v in arrays.items()}
        for k, v in {**meta, **strings}.items():
            out[k] = np.asarray(v)
        if columns is not None:
            out["columns"] = np.asarray(columns, dtype=str).reshape(-1)
        with open(path, "wb") as f:  # a file object: np.savez would append .npz to a str path
            np.savez_compressed(f, **out)
        return path
    h5py = _h5py()
    with h5py.File(path, "w") as f:
        for k, v in meta.items():
            f.attrs[k] = v
        f.attrs["source"] = strings["source"]
        f.create_dataset("case_text", data=strings["case_text"], dtype=h5py.string_dtype())
        for k, v in arrays.items():
            f.create_dataset(k, data=v)
        if columns is not None:
            f["data"].attrs["columns"] = columns
            g = f.create_group("columns")
            data = np.asarray(arrays["data"])
            for j, c in enumerate(columns):
                g.create_dataset(c, data=data[:, j])
    return path


def _str(v) -> str:
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray):
        return _str(v[()])
    return str(v)


def _build(kind: str, arrays: Dict[str, np.ndarray], meta: Dict[str, Any], columns, path: str) -> Result:
    completed, message = bool(meta["completed"]), _str(meta["message"])
    t: Any
    if kind == "Table":
        t = Table(columns, arrays["data"], completed, message, _str(meta.get("case_text", "")), _str(meta.get("source", "")))
    elif kind in _ARRAYS:
        cls = StaticResult if kind == "StaticResult" else DynamicResult
        kw: Dict[str, Any] = {n: arrays.get(n) for n in _ARRAYS[kind]}
        t = cls(completed=completed, message=message, **kw)
    else:
        raise _core.InputError(f"{path}: unknown result kind '{kind}' (not written by slidebeam.save?)")
    t.metadata = {"slidebeam_version": _str(meta["slidebeam_version"]), "format": int(meta["format"]), "path": path}
    return t


def load(path) -> Result:
    """Reads a result written by save()/Table.save(): a Table, StaticResult or DynamicResult
    with `.metadata` (slidebeam_version, format, path)."""
    path = os.fspath(path)
    fmt = _format_of(path)
    if fmt == "npz":
        with np.load(path, allow_pickle=False) as z:
            if "kind" not in z.files:
                raise _core.InputError(f"{path}: not a slidebeam result file (no 'kind' entry)")
            kind = _str(z["kind"])
            names = ("data",) if kind == "Table" else _ARRAYS.get(kind, ())
            arrays = {n: z[n] for n in names if n in z.files}
            meta = {k: z[k][()] for k in ("format", "slidebeam_version", "completed", "message", "case_text", "source")
                    if k in z.files}
            columns = [str(c) for c in z["columns"]] if "columns" in z.files else None
    else:
        h5py = _h5py()
        with h5py.File(path, "r") as f:
            if "kind" not in f.attrs:
                raise _core.InputError(f"{path}: not a slidebeam result file (no 'kind' attribute)")
            kind = _str(f.attrs["kind"])
            names = ("data",) if kind == "Table" else _ARRAYS.get(kind, ())
            arrays = {n: f[n][()] for n in names if n in f}
            meta = {k: f.attrs[k] for k in ("format", "slidebeam_version", "completed", "message", "source")}
            meta["case_text"] = f["case_text"][()]
            columns = [_str(c) for c in f["data"].attrs["columns"]] if kind == "Table" else None
    if int(meta.get("format", 0)) > FORMAT:
        raise _core.InputError(f"{path}: format {int(meta['format'])} is newer than this slidebeam reads ({FORMAT})")
    return _build(kind, arrays, meta, columns, path)
