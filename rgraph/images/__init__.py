"""rgraph.images."""
