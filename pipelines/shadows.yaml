# Deferred PBR with shadow maps for the lights that cast shadows (`shadow: true` in the scene): one depth
# pass per shadow map into a shared atlas, comparison sampling with PCF in the composition. Without a
# shadow-casting light it is exactly pbr.yaml (the passes are culled and nothing is allocated).
version: 1
extends: pbr.yaml
include: [fragments/shadows.yaml]
name: shadows
description: "pbr + shadow maps (directional: fitted orthographic; point: cube faces) with PCF."
