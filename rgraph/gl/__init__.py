"""rgraph.gl."""
