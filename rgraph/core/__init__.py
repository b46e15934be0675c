"""The floor every layer stands on: errors and locations, texture formats, sizes, the shader contract.

May import only the standard library (and itself).
"""
