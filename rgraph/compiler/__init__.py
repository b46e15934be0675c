"""rgraph.compiler."""
