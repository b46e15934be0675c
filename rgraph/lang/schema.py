"""JSON Schema of a file model, for editors (yaml-language-server)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

__all__ = ["json_schema"]


def json_schema(model: type[BaseModel], title: str) -> dict[str, Any]:
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = title
    return schema
