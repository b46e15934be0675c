"""The GL layer: context, resources, programs, pass kinds, executor, timers, readback.

The only package that imports moderngl. May import every layer below it (core, lang, scene, compiler).
"""
