"""JSON Schema of a file model, for editors (yaml-language-server).

pydantic's schema of a model describes a *complete* file after its shorthands are expanded; editors see
each file alone, and many files are partial: a pipeline that ``extends`` another overrides a pass by
its name with only the keys it changes (no ``kind``), a fragment has no ``outputs``, a param override
no ``type``. So the schema editors get accepts every file the loader accepts: the shorthands are in it
(``json_schema_input_type`` on their validators), no key is required, and the pass kinds are ``anyOf``
(a partial pass matches any; a ``kind`` given still selects its keys), and a key may be ``null`` (how an
overriding file deletes what it extends; an unknown key only so). Unknown keys and wrong types
stay errors, which is what an editor's red line is for; what is missing is the linter's to say
(``rgraph lint``, with the merged file and a line number).
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

__all__ = ["json_schema"]


def _accept_partial(node: Any) -> Any:
    """``node`` with every ``required`` list dropped, every ``oneOf`` an ``anyOf`` and every property
    nullable (recursively)."""
    if isinstance(node, dict):
        out: dict[str, Any] = {}
        for k, v in node.items():
            if k in ("required", "discriminator"):  # discriminator: an OpenAPI keyword validators ignore
                continue
            if k == "properties" and isinstance(v, dict):
                out[k] = {name: {"anyOf": [_accept_partial(s), {"type": "null"}]} for name, s in v.items()}
                continue
            if k == "additionalProperties":  # a mapping's entry may be deleted; an unknown key only so
                out[k] = {"type": "null"} if v is False else {"anyOf": [_accept_partial(v), {"type": "null"}]}
                continue
            out["anyOf" if k == "oneOf" else k] = _accept_partial(v)
        return out
    if isinstance(node, list):
        return [_accept_partial(v) for v in node]
    return node


def json_schema(model: type[BaseModel], title: str) -> dict[str, Any]:
    schema: dict[str, Any] = _accept_partial(model.model_json_schema())
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = title
    return schema
