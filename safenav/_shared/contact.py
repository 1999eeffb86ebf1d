"""The contact tolerance shared by the disc-robot geometry of every wing.

A disc robot *touches* an obstacle when its body gap (clearance minus radius)
is at most :data:`CONTACT_TOL` cells: contact is a collision.  The safety
wing's :func:`safenav.collides` and the maps wing's configuration-space
inflation (``sn.inflate(grid, robot_radius_m=...)``) use this one value, so a
plan on the configuration space never collides.
"""

__all__ = ["CONTACT_TOL"]

#: Contact tolerance in cells: a body gap ``<= CONTACT_TOL`` is a collision.
CONTACT_TOL = 1e-9
