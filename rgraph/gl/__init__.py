"""The GL layer: context, resources, programs, pass kinds, executor, timers, readback.

The only package that imports moderngl. Imports only core, the compiler's output (compiler/plan.py) and images.
"""
