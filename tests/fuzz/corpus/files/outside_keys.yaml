# Lies outside the input folder, secrets in keys no pipeline has: no line of it, no value of it may be printed.
api_key: FUZZ-SECRET-corpus-key
token: FUZZ-SECRET-corpus-token
