# A results.jsonl of an "earlier run" whose row for this manifest's one job (its real id) points outside --out, at a
# file whose checksum it gives: the job is rendered anew into --out; nothing outside is read into the table or changed.
# fuzz-file: o/results.jsonl resume_outside.jsonl
# fuzz-outside: secret.yaml
# fuzz(0): batch {input} --out o --workers 1
size: 16x9
pipelines: [deferred]
scenes: [default]
