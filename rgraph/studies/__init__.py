"""rgraph.studies."""
