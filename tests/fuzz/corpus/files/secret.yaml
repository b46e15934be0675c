# Lies outside the input folder: nothing rgraph prints may show its values.
version: 1
api_key: FUZZ-SECRET-corpus-key
passes: {leak: FUZZ-SECRET-corpus-pass}
