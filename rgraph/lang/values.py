"""The value types of the pipeline language: a number or a ``${...}`` expression, a format name or one, a
uniform's value. Each is a pydantic type whose validator gives the one-line message a user sees."""

from __future__ import annotations

import math
from typing import Annotated, Any

from pydantic import PlainValidator, WithJsonSchema
from pydantic_core import PydanticCustomError

from ..core.formats import FORMAT_NAMES
from .expr import suggest

__all__ = ["IntOrExpr", "FloatOrExpr", "BoolOrExpr", "FormatOrExpr", "Scalar", "UniformValue", "enum_or_expr", "enum_or_expr_schema"]


def _number_or_expr(kind: type) -> Any:
    """A validator accepting a number of ``kind`` or a ``${...}`` string (evaluated by the compiler)."""
    name = "integer" if kind is int else "number"

    def validate(value: Any) -> Any:
        if isinstance(value, bool):
            raise PydanticCustomError("wrong_type", f"expected {name}, got a boolean")
        if isinstance(value, str):
            if "${" in value:
                return value
            raise PydanticCustomError("wrong_type", f"expected {name} or '${{expr}}', got string {value!r}")
        if kind is int:
            if isinstance(value, int):
                return value
            if isinstance(value, float) and value.is_integer():
                return int(value)
        elif isinstance(value, (int, float)):
            try:
                return float(value)
            except OverflowError:  # an integer of hundreds of digits: no float holds it
                raise PydanticCustomError("wrong_type", f"expected a number, got an integer of {len(str(value))} "
                                          "digits (beyond any float)") from None
        raise PydanticCustomError("wrong_type", f"expected {name}, got {type(value).__name__} {value!r}")

    return validate


def _number_or_expr_schema(name: str) -> dict[str, Any]:
    return {"anyOf": [{"type": name}, {"type": "string", "pattern": r"\$\{"}]}


IntOrExpr = Annotated[int | str, PlainValidator(_number_or_expr(int)), WithJsonSchema(_number_or_expr_schema("integer"))]
FloatOrExpr = Annotated[float | str, PlainValidator(_number_or_expr(float)),
                        WithJsonSchema(_number_or_expr_schema("number"))]


def _bool_or_expr(value: Any) -> Any:
    if isinstance(value, bool) or (isinstance(value, str) and "${" in value):
        return value
    raise PydanticCustomError("wrong_type", f"expected a boolean or '${{expr}}', got {type(value).__name__} {value!r}")


BoolOrExpr = Annotated[bool | str, PlainValidator(_bool_or_expr),
                       WithJsonSchema({"anyOf": [{"type": "boolean"}, {"type": "string", "pattern": r"\$\{"}]})]


def _format(value: Any) -> str:
    if isinstance(value, str) and (value in FORMAT_NAMES or "${" in value):
        return value
    hint = suggest(str(value), FORMAT_NAMES) if isinstance(value, str) else ""
    raise PydanticCustomError("bad_enum", f"unknown format {value!r}{hint}; expected one of {', '.join(FORMAT_NAMES)} or '${{param}}'")


FormatOrExpr = Annotated[str, PlainValidator(_format),
                         WithJsonSchema({"anyOf": [{"enum": list(FORMAT_NAMES)}, {"type": "string", "pattern": r"\$\{"}]})]

def enum_or_expr(choices: tuple[str, ...]) -> Any:
    """The validator of one of ``choices`` or a ``${...}`` string that the compiler evaluates to one (``load:
    "${'load' if taa.history else 'clear'}"``): a variant's attachment ops follow its params like its sizes do.
    Use as ``Annotated[str, PlainValidator(enum_or_expr(C)), WithJsonSchema(enum_or_expr_schema(C))]``."""
    def validate(value: Any) -> str:
        if isinstance(value, str) and (value in choices or "${" in value):
            return value
        hint = suggest(str(value), choices) if isinstance(value, str) else ""
        shown = f"{value!r}" if isinstance(value, str) else f"{type(value).__name__} {value!r}"
        quoted = ", ".join(repr(c) for c in choices[:-1]) + f" or {choices[-1]!r}"
        raise PydanticCustomError("bad_enum", f"expected one of {quoted} (or '${{expr}}'), got {shown}{hint}")

    return validate


def enum_or_expr_schema(choices: tuple[str, ...]) -> dict[str, Any]:
    return {"anyOf": [{"enum": list(choices)}, {"type": "string", "pattern": r"\$\{"}]}


Scalar = bool | int | float | str


def _uniform_value(value: Any) -> Any:
    """A uniform's value: a number, a boolean, a ``${...}`` string, a vector (list of numbers) or an array of
    vectors or matrices (list of lists of numbers, or one flat list)."""
    def number(v: Any) -> bool:
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    if isinstance(value, bool) or number(value) or (isinstance(value, str) and "${" in value):
        return value
    if isinstance(value, list) and value and len(value) <= 4096:
        if all(number(v) or (isinstance(v, str) and "${" in v) for v in value):
            return value
        if all(isinstance(v, list) and v and all(number(x) for x in v) and len(v) == len(value[0]) for v in value):
            return value
    raise PydanticCustomError("wrong_type", f"a uniform value is a number, a boolean, '${{expr}}', a list of numbers or a "
                              f"list of equal-length lists of numbers; got {value!r}")


UniformValue = Annotated[Any, PlainValidator(_uniform_value),
                         WithJsonSchema({"anyOf": [{"type": ["number", "boolean", "string"]},
                                                   {"type": "array", "items": {"type": ["number", "string"]}},
                                                   {"type": "array", "items": {"type": "array", "items": {"type": "number"}}}]})]
