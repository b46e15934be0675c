# Everything at once, in its fastest form: depth pre-pass, Lambert and PBR G-buffers, SSAO (64
# samples, compute) and its blur, the composition (compute), SSR (compute march and apply) and shadow maps
# for the lights that cast shadows, image-based lighting where the scene has an environment.
# Passes a scene does not call for are culled.
version: 1
extends: ssao_compute.yaml
include: [fragments/composition_compute.yaml, fragments/ssr.yaml, fragments/ssr_compute.yaml, fragments/ssr_apply_compute.yaml,
          fragments/shadows.yaml, fragments/ibl.yaml, fragments/aov_compute.yaml]
name: full
description: pre-pass + PBR G-buffer + SSAO 64 (compute) + blur + composition (compute) + SSR (compute).
