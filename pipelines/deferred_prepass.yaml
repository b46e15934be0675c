# The base deferred pipeline with the practice's depth pre-pass.
version: 1
extends: deferred.yaml
include: [fragments/prepass.yaml]
name: deferred_prepass
description: deferred + depth pre-pass (G-buffer loads the depth, tests LESS_OR_EQUAL, writes nothing).
