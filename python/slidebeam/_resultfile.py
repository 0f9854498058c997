"""The file layout of saved results: named arrays and strings to .npz (numpy, always
available, no pickles) or .h5/.hdf5 (h5py, optional), and back. This module knows the
layout, not the result classes: slidebeam.results writes its classes through write(),
slidebeam.storage builds them again from read().

Layout (format 1). npz: one array per entry, strings as 0-d unicode arrays; "kind" is
"Table", "StaticResult" or "DynamicResult". h5: root attributes kind, format,
slidebeam_version, completed, message, source; datasets case_text (string), and the
arrays (Table: "data" with attribute "columns", plus one dataset per column under
/columns for HDF5 browsers).

A Table with the nodal shape of its rows ([output] shape = true) adds the (rows, nodes)
arrays nodal_x, nodal_y, nodal_theta, nodal_u1, nodal_u2 (and nodal_x1, nodal_x2 for
sliding beams): npz entries of those names, h5 datasets /nodal/x, /nodal/y, ... (files
without them read back as before). With its element forces ([output] forces = true) it adds
the (rows, elements) arrays forces_N1, forces_V1, forces_M1, forces_N2, forces_V2, forces_M2
(h5: /forces/N1, ...)."""
from __future__ import annotations

import contextlib
import os
import tempfile
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from . import _core
from ._version import __version__

FORMAT = 1
#: The arrays each kind of result stores (the fields of the result classes of the same name).
ARRAYS = {
    "Table": ("data", "nodal_x", "nodal_y", "nodal_theta", "nodal_u1", "nodal_u2", "nodal_x1", "nodal_x2", "forces_N1",
              "forces_V1", "forces_M1", "forces_N2", "forces_V2", "forces_M2"),
    "StaticResult": ("load_factor", "displacements", "iterations", "nodes"),
    "DynamicResult": ("t", "displacements", "velocities", "accelerations", "kinetic_energy", "strain_energy", "iterations",
                      "nodes"),
}


def _h5_name(array: str) -> str:
    """The HDF5 path of an array: the nodal shape in the group /nodal (nodal_x -> nodal/x),
    the element forces in /forces (forces_N1 -> forces/N1)."""
    for group in ("nodal", "forces"):
        if array.startswith(group + "_"):
            return group + "/" + array[len(group) + 1:]
    return array


def format_of(path: str) -> str:
    """"npz" or "h5" from the extension of `path` (InputError for any other)."""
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


def as_str(v) -> str:
    """A string read back from either format (bytes, 0-d arrays, numpy strings)."""
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray):
        return as_str(v[()])
    return str(v)


@contextlib.contextmanager
def replaced_atomically(path: str):
    """Yields a temporary path beside `path`; when the block succeeds the file replaces
    `path` in one rename, when it fails (a full disk, an I/O error) the temporary file is
    removed and an OSError names `path` and the OS reason: an existing file is never left
    half-written (issue #22)."""
    path = os.fspath(path)
    if os.path.exists(path) and not os.path.isfile(path):  # a device or pipe (/dev/stdout): written in place
        try:
            yield path
        except OSError as e:
            raise OSError(e.errno, f"cannot write '{path}': {e.strerror or e}") from e
        return
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".", suffix=".part", dir=folder)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # the mode a plain open() would give
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise OSError(e.errno, f"cannot write '{path}': {e.strerror or e}; an existing file is left as it was") from e
        raise


def write(path: str, kind: str, arrays: Dict[str, Any], strings: Dict[str, str], columns: Optional[List[str]],
          completed: bool, message: str) -> str:
    """Writes one result: its `arrays`, `strings` (case_text, source), the Table's
    `columns` (None for other kinds), completed, message, the format and this slidebeam's
    version. Returns the path."""
    fmt = format_of(path)
    meta = {"kind": kind, "format": FORMAT, "slidebeam_version": __version__, "completed": bool(completed),
            "message": str(message)}
    if fmt == "npz":
        out: Dict[str, Any] = {k: np.asarray(v) for k, v in arrays.items()}
        for k, v in {**meta, **strings}.items():
            out[k] = np.asarray(v)
        if columns is not None:
            out["columns"] = np.asarray(columns, dtype=str).reshape(-1)
        with replaced_atomically(path) as tmp, open(tmp, "wb") as f:  # a file object: np.savez would append .npz to a str path
            np.savez_compressed(f, **out)
        return path
    h5py = _h5py()
    with replaced_atomically(path) as tmp, h5py.File(tmp, "w") as f:
        for k, v in meta.items():
            f.attrs[k] = v
        f.attrs["source"] = strings["source"]
        f.create_dataset("case_text", data=strings["case_text"], dtype=h5py.string_dtype())
        for k, v in arrays.items():
            f.create_dataset(_h5_name(k), data=v)
        if columns is not None:
            f["data"].attrs["columns"] = columns
            g = f.create_group("columns")
            data = np.asarray(arrays["data"])
            for j, c in enumerate(columns):
                g.create_dataset(c, data=data[:, j])
    return path


def read(path: str) -> Tuple[str, Dict[str, np.ndarray], Dict[str, Any], Optional[List[str]]]:
    """(kind, arrays, meta, columns) of a file written by write(): meta holds format,
    slidebeam_version, completed, message, case_text and source as stored. InputError
    for a file that is not a slidebeam result or has a newer format."""
    fmt = format_of(path)
    if fmt == "npz":
        with np.load(path, allow_pickle=False) as z:
            if "kind" not in z.files:
                raise _core.InputError(f"{path}: not a slidebeam result file (no 'kind' entry)")
            kind = as_str(z["kind"])
            names = ARRAYS.get(kind, ())
            arrays = {n: z[n] for n in names if n in z.files}
            meta = {k: z[k][()] for k in ("format", "slidebeam_version", "completed", "message", "case_text", "source")
                    if k in z.files}
            columns = [str(c) for c in z["columns"]] if "columns" in z.files else None
    else:
        h5py = _h5py()
        with h5py.File(path, "r") as f:
            if "kind" not in f.attrs:
                raise _core.InputError(f"{path}: not a slidebeam result file (no 'kind' attribute)")
            kind = as_str(f.attrs["kind"])
            names = ARRAYS.get(kind, ())
            arrays = {n: f[_h5_name(n)][()] for n in names if _h5_name(n) in f}
            meta = {k: f.attrs[k] for k in ("format", "slidebeam_version", "completed", "message", "source")}
            meta["case_text"] = f["case_text"][()]
            columns = [as_str(c) for c in f["data"].attrs["columns"]] if kind == "Table" else None
    if int(meta.get("format", 0)) > FORMAT:
        raise _core.InputError(f"{path}: format {int(meta['format'])} is newer than this slidebeam reads ({FORMAT})")
    return kind, arrays, meta, columns
