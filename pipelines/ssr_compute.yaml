# Screen-space reflections with the ray march as a compute pass.
version: 1
extends: pbr_prepass.yaml
include: [fragments/ssr.yaml, fragments/ssr_compute.yaml]
name: ssr_compute
description: pbr_prepass + screen-space reflections (compute).
