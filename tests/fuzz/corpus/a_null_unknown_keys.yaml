# Misspelled keys with no value (`colour:` is `colour: null`): null deletes a key of the base, but these keys exist
# nowhere, so they should be unknown keys, not silently dropped. (pipelines/deferred.yaml's `material` AOV has the
# same problem: its flow-mapping description is cut at the first comma, the rest becomes null keys.)
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
extends: deferred
passes:
  composition:
    colour:
    fragmnet:
outputs:
  aovs:
    albedo: {texture: gbuf_albedo, description: albedo (linear, no texture)}
