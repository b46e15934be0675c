"""rgraph.core."""
