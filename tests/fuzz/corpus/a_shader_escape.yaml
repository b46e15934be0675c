# Shader paths that leave the shader roots: the secret next door, /etc/passwd, an #include that climbs out.
# fuzz-outside: secret.yaml
# fuzz-file: include_escape.frag
# fuzz(1): lint {input}
# fuzz(2): plan {input}
# fuzz(2): render {input} default -o out.exr --size 16x16
version: 1
extends: deferred
passes:
  composition:
    fragment: ../outside/secret.yaml
  aov_position:
    fragment: /etc/passwd
  extra:
    kind: fullscreen
    fragment: include_escape.frag
    color: [{target: position_aov}]
