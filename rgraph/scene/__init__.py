"""rgraph.scene."""
