# Everything at once, in its fastest form: depth pre-pass, Lambert and PBR G-buffers, SSAO (64
# samples, compute) and its blur, composition, and SSR (compute). Passes a scene does not call for
# are culled.
version: 1
extends: ssao_compute.yaml
include: [fragments/ssr.yaml, fragments/ssr_compute.yaml]
name: full
description: pre-pass + PBR G-buffer + SSAO 64 (compute) + blur + composition + SSR (compute).
