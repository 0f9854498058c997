"""A minimal TOML writer for case dictionaries (nested tables, arrays of tables,
numbers, strings, booleans and arrays), so that a dict runs through the same C++ case
parser as a file does; and the reader of case text into dicts (tomllib)."""
from __future__ import annotations

import math
from typing import Any

from . import _core

try:
    import tomllib  # the standard library, Python >= 3.11
except ModuleNotFoundError:  # pragma: no cover - Python < 3.11
    try:
        import tomli as tomllib  # optional dependency (Python < 3.11 only)
    except ModuleNotFoundError:
        tomllib = None


def _value(v: Any, key: str) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, key) for x in v) + "]"
    if hasattr(v, "tolist"):  # numpy scalars and arrays
        return _value(v.tolist(), key)
    raise TypeError(f"{key}: cannot write a value of type {type(v).__name__} to a case")


def _is_table_array(v: Any) -> bool:
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def dumps(d: dict, prefix: str = "") -> str:
    lines = []
    for k, v in d.items():
        if not isinstance(v, dict) and not _is_table_array(v):
            lines.append(f"{k} = {_value(v, prefix + k)}")
    for k, v in d.items():
        name = prefix + k
        if isinstance(v, dict):
            lines.append(f"\n[{name}]")
            lines.append(dumps(v, name + "."))
        elif _is_table_array(v):
            for item in v:
                lines.append(f"\n[[{name}]]")
                lines.append(dumps(item, name + "."))
    return "\n".join(line for line in lines if line != "")


def loads(text: str, source: str = "case") -> dict:
    """The dict of a case's TOML text; a syntax error is an InputError naming `source`."""
    if tomllib is None:  # pragma: no cover
        raise _core.InputError(f"{source}: reading case files needs Python >= 3.11 (tomllib) or the 'tomli' package")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise _core.InputError(f"{source}: {e}") from None
