"""The batch layer: a manifest of pipelines × scenes × settings × cameras × sizes rendered as one job per EXR,
on a pool of workers (in-process, or Ray actors on this machine or a cluster), resumable from its results table.

Above the renderer and the studies, below the command line; Ray is imported only when a Ray pool is built.
"""
