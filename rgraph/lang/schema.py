"""JSON Schema of pipeline and scene files, for editors (yaml-language-server)."""

from __future__ import annotations

from typing import Any

__all__ = ["json_schema"]


def json_schema(kind: str = "pipeline") -> dict[str, Any]:
    from .model import Pipeline
    from ..scene.model import SceneFile

    model = Pipeline if kind == "pipeline" else SceneFile
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = f"rgraph {kind} file"
    return schema
