"""Images: EXR I/O and atomic writes (``exr``), previews and contact sheets (``display``), tolerant
comparison (``compare``). May import only :mod:`rgraph.core`; GL-free."""
