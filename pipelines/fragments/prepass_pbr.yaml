# Fragment: the PBR G-buffer pass against the pre-pass depth (include after fragments/prepass.yaml).
passes:
  gbuffer_pbr:
    depth: {target: depth, load: load, test: true, compare: less_equal, write: false}
