"""Typed pipeline params and their ``--set name=value`` overrides."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Protocol, TypeVar

from ..core.errors import Diagnostic, Loc, PipelineError, YAMLError
from .expr import suggest
from .yaml_tree import parse_scalar

__all__ = ["coerce_param", "parse_set", "resolve_params"]

_VEC = {"vec2": 2, "vec3": 3, "vec4": 4}


class ParamSpec(Protocol):
    """What a param declares (``rgraph.lang.model.Param`` is one): its type, range and choices."""

    @property
    def type(self) -> str: ...

    min: float | None
    max: float | None
    choices: list[str] | None
    default: Any


_Coerce = Callable[[ParamSpec, Any, str], Any]  # a checker: (param, value, what) -> the typed value


def coerce_param(param: ParamSpec, value: Any, what: str = "value") -> Any:
    """Check ``value`` against the param's type, range and choices; return it typed.

    Raises ``ValueError`` with a message fit for a one-line error. One checker per type (:data:`_COERCE`), so
    each type's rules read on their own; a type outside the table is checked as a float, as it always was.
    """
    coerce: _Coerce = _COERCE.get(param.type, _coerce_float)
    return coerce(param, value, what)


def _coerce_bool(param: ParamSpec, value: Any, what: str) -> bool:
    if isinstance(value, bool):
        return value
    raise ValueError(f"{what} must be a boolean, got {value!r}")


def _coerce_str(param: ParamSpec, value: Any, what: str) -> str:
    if isinstance(value, str):
        return value
    raise ValueError(f"{what} must be a string, got {value!r}")


def _coerce_enum(param: ParamSpec, value: Any, what: str) -> str:
    if isinstance(value, str) and param.choices and value in param.choices:
        return value
    raise ValueError(f"{what} must be one of {', '.join(param.choices or [])}; got {value!r}")


def _coerce_vec(param: ParamSpec, value: Any, what: str) -> list[float]:
    """A vecN: a list of N finite numbers in the param's range, or ``--set``'s text ``1,2,3`` (or ``[1,2,3]``)."""
    n = _VEC[param.type]
    if isinstance(value, str):
        value = _vec_from_text(value, n, what)
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ValueError(f"{what} must be a list of {n} numbers, got {value!r}")
    for v in value:
        if not _is_finite_number(v):
            raise ValueError(f"{what} must be {n} finite numbers, got {value!r}")
        _component_in_range(param, v, what)
    return [float(v) for v in value]


def _component_in_range(param: ParamSpec, v: float, what: str) -> None:
    """One vector component within the param's min..max (a vector's range bounds every component)."""
    if (param.min is not None and v < param.min) or (param.max is not None and v > param.max):
        raise ValueError(f"{what} {_num(v)} is outside {_num(param.min) if param.min is not None else '-inf'}.."
                         f"{_num(param.max) if param.max is not None else 'inf'}")


def _vec_from_text(text: str, n: int, what: str) -> list[float]:
    """``1,2,3`` or ``[1, 2, 3]`` as numbers (empty items dropped); their count is checked by the caller."""
    items = [v for v in text.replace("[", "").replace("]", "").split(",") if v.strip()]
    try:
        return [float(v) for v in items]
    except ValueError:
        raise ValueError(f"{what} must be {n} numbers") from None


def _is_finite_number(v: Any) -> bool:
    """An int or float (not a bool) that fits in 64 bits and is finite."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    return not (isinstance(v, int) and v.bit_length() > 63) and math.isfinite(v)


def _coerce_int(param: ParamSpec, value: Any, what: str) -> int:
    _check_number(value, what, "an integer")
    if isinstance(value, float) and not value.is_integer():
        raise ValueError(f"{what} must be an integer, got {value!r}")
    return _in_range(param, int(value), what)


def _coerce_float(param: ParamSpec, value: Any, what: str) -> float:
    _check_number(value, what, "a number")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{what} must be finite, got {number!r}")
    return _in_range(param, number, what)


def _check_number(value: Any, what: str, want: str) -> None:
    """A number param's value must be an int or float (a bool is neither here) of at most 64 bits."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{what} must be {want}, got {value!r}")
    if isinstance(value, int) and value.bit_length() > 63:
        raise ValueError(f"{what} must fit in 64 bits, got an integer of {len(str(abs(value)))} digits")


_N = TypeVar("_N", int, float)


def _in_range(param: ParamSpec, value: _N, what: str) -> _N:
    if param.min is not None and value < param.min:
        raise ValueError(f"{what} {value} is below the minimum {_num(param.min)}")
    if param.max is not None and value > param.max:
        raise ValueError(f"{what} {value} is above the maximum {_num(param.max)}")
    return value


_COERCE: dict[str, _Coerce] = {
    "bool": _coerce_bool, "str": _coerce_str, "enum": _coerce_enum, "int": _coerce_int, "float": _coerce_float,
    **{t: _coerce_vec for t in _VEC},
}


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(x)


def parse_set(text: str) -> tuple[str, Any]:
    """Split ``name=value`` and read the value as a YAML scalar (``32``, ``true``, ``0.5``)."""
    if "=" not in text:
        raise ValueError(f"--set {text!r}: expected name=value")
    name, _, raw = text.partition("=")
    name = name.strip()
    if not name:
        raise ValueError(f"--set {text!r}: empty name")
    if "\n" in raw or "\r" in raw:
        raise ValueError(f"--set {name}: a value is one line (it has a line break)")
    try:
        value = parse_scalar(raw) if raw.strip() else ""
    except YAMLError as exc:
        if exc.diagnostics[0].rule != "yaml-syntax":  # too large or too deep: refused, not taken as text
            raise ValueError(f"--set {name}: {exc.diagnostics[0].message}") from None
        value = raw
    if isinstance(value, (dict,)) or value is None:
        value = raw
    return name, value


def resolve_params(
    params: Mapping[str, ParamSpec],
    overrides: Sequence[str],
    locate_param: Any,
    pipeline_loc: Loc,
) -> dict[str, Any]:
    """Defaults overlaid with ``--set`` overrides, every value checked.

    A bad override is reported at ``--set`` (the mistake is on the command line, and a built-in
    pipeline's declaration may be deep in site-packages), naming where the param is declared
    (``locate_param(name)``) and, for an unknown one, the pipeline (``pipeline_loc``).
    """
    values = {name: p.default for name, p in params.items()}
    for name, p in params.items():
        values[name] = coerce_param(p, p.default, "default")
    diags: list[Diagnostic] = []
    for i, text in enumerate(overrides, start=1):  # located at the i-th --set (line i)
        at = Loc("--set", i, 1)
        try:
            name, raw = parse_set(text)
        except ValueError as exc:
            diags.append(Diagnostic(at, "error", str(exc), "bad-set"))
            continue
        if name not in params:
            diags.append(Diagnostic(at, "error", f"the pipeline {pipeline_loc.file} has no "
                                    f"param {name!r}{suggest(name, params)}", "bad-set"))
            continue
        try:
            values[name] = coerce_param(params[name], raw, name)  # the location says --set (or the script event)
        except ValueError as exc:
            diags.append(Diagnostic(at, "error", f"{exc} (declared at {locate_param(name)})", "bad-set"))
    if diags:
        raise PipelineError(diags)
    return values
