"""Saving and loading results: Table (run_case, SlidingBeam.run, sweeps), StaticResult and
DynamicResult to .npz (numpy, always available, no pickles) or .h5/.hdf5 (h5py, optional).

Every file holds the arrays of the result, its completed flag and message, the TOML text
of the case that produced it (Tables; "" for Model runs), the nodal shape of its rows when
recorded ([output] shape = true) and the slidebeam version that wrote it, so a saved run
says how to reproduce itself::

    table = sb.run_case("reverse-spaghetti")
    table.save("rs.npz")                     # or "rs.h5"
    back = sb.load("rs.npz")                 # a Table again: back.case_text, back.metadata
    sb.run_case(back.case())                 # the same run

The file layout (format 1) is slidebeam._resultfile's; the result classes write
themselves through it (Table.save, in slidebeam.results), and load() builds them again."""
from __future__ import annotations

import os
from typing import Any, Dict, Union

from . import _core, _resultfile
from ._resultfile import FORMAT, as_str
from .results import DynamicResult, StaticResult, Table, write_result

__all__ = ["FORMAT", "load", "save"]

Result = Union[Table, StaticResult, DynamicResult]


def save(result: Result, path) -> str:
    """Writes `result` to `path` (.npz or .h5/.hdf5); returns the path."""
    return write_result(result, path)


def _build(kind: str, arrays: Dict[str, Any], meta: Dict[str, Any], columns, path: str) -> Result:
    completed, message = bool(meta["completed"]), as_str(meta["message"])
    t: Any
    if kind == "Table":
        t = Table(columns, arrays["data"], completed, message, as_str(meta.get("case_text", "")),
                  as_str(meta.get("source", "")))
        nodal = {n[len("nodal_"):]: a for n, a in arrays.items() if n.startswith("nodal_")}
        if nodal:
            t.set_nodal(nodal)
        forces = {n[len("forces_"):]: a for n, a in arrays.items() if n.startswith("forces_")}
        if forces:
            t.set_element_forces(forces)
    elif kind in _resultfile.ARRAYS:
        cls = StaticResult if kind == "StaticResult" else DynamicResult
        kw: Dict[str, Any] = {n: arrays.get(n) for n in _resultfile.ARRAYS[kind]}
        t = cls(completed=completed, message=message, **kw)
    else:
        raise _core.InputError(f"{path}: unknown result kind '{kind}' (not written by slidebeam.save?)")
    t.metadata = {"slidebeam_version": as_str(meta["slidebeam_version"]), "format": int(meta["format"]), "path": path}
    return t


def load(path) -> Result:
    """Reads a result written by save()/Table.save(): a Table, StaticResult or DynamicResult
    with `.metadata` (slidebeam_version, format, path)."""
    path = os.fspath(path)
    kind, arrays, meta, columns = _resultfile.read(path)
    return _build(kind, arrays, meta, columns, path)
