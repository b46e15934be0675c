# Expressions and YAML tags smuggled in through --set.
# fuzz(2): plan deferred --set "hdr_format=${__import__('os').system('echo pwned')}"
# fuzz(2): plan deferred --set "hdr_format=!!python/object/apply:os.system [echo pwned]"
# fuzz(2): plan ssao --set "ssao.samples=${9**9**9}"
# fuzz(2): plan ssao --set ssao.samples=1e400
# fuzz(2): plan ssao --set ssao.samples=nan
# fuzz(2): plan ssao --set ssao.radius=inf
version: 1
