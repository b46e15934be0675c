# Screen-space reflections on the pre-pass PBR deferred pipeline (fragment SSR pass).
version: 1
extends: pbr_prepass.yaml
include: [fragments/ssr.yaml]
name: ssr
description: pbr_prepass + screen-space reflections.
