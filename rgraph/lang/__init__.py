"""rgraph.lang."""
