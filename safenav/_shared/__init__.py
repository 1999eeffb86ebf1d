"""Internals shared by several wings of safenav: seeded generators, where files live, deprecations.

Nothing here is public API; the wings import from it, users should not.
"""
