"""The one bounded store of what planning keeps between calls (private to the planning wing).

What is cheap stays with a grid's tables (:class:`safenav.planning._prepared.MapTables`:
the legal-move masks, 1 byte per cell per set of moves, and the JPS bitsets, half
a byte per cell) and goes when the grid goes.  Everything larger -- the
one-call searches of :func:`safenav.astar` and :func:`safenav.shortest_path`
with their work arrays (16 bytes per cell), the escape search's tables (9
bytes per cell), the obstacle rings of error messages (8 bytes per cell) --
lives in :data:`MEMO`, one least-recently-used store bounded in bytes over all
grids: an entry over the bound is not kept, the oldest go first, and a grid's
entries go with the grid.  Nothing is pooled from a finaliser.
:func:`safenav.clear_caches` empties it.

Examples
--------
>>> lru = ByteLRU(100)
>>> lru.put(("map", "a"), "A", 60)
'A'
>>> lru.put(("map", "b"), "B", 60)  # over the bound: "a", the oldest, goes
'B'
>>> lru.get(("map", "a")) is None, lru.get(("map", "b")), lru.nbytes
(True, 'B', 60)
>>> lru.drop_map("map"); len(lru), lru.nbytes
(0, 0)
"""

import threading
from collections import OrderedDict

__all__ = ["MEMO", "MEMO_BYTES", "ByteLRU"]

#: The bound of :data:`MEMO`, in bytes.
MEMO_BYTES = 64 << 20


class ByteLRU:
    """A least-recently-used store of values keyed ``(map_key, item)``, bounded in bytes."""

    def __init__(self, max_bytes):
        self.max_bytes = int(max_bytes)
        self.items = OrderedDict()  # key -> (value, nbytes)
        self.nbytes = 0
        # re-entrant: freeing a value can drop the last reference to a grid, whose finaliser
        # (``_prepared._forget``) calls :meth:`drop_map` -- possibly while this lock is held
        self.lock = threading.RLock()

    def __len__(self):
        return len(self.items)

    def get(self, key):
        """The value kept under ``key`` (now the most recent), or ``None``."""
        with self.lock:
            item = self.items.get(key)
            if item is None:
                return None
            self.items.move_to_end(key)
            return item[0]

    def put(self, key, value, nbytes):
        """Keep ``value`` (``nbytes`` large) unless it alone is over the bound; returns ``value``."""
        nbytes = int(nbytes)
        freed = []  # values let go only after the lock is released (their finalisers may call back)
        with self.lock:
            old = self.items.pop(key, None)
            if old is not None:
                self.nbytes -= old[1]
                freed.append(old)
            if nbytes <= self.max_bytes:
                self.items[key] = (value, nbytes)
                self.nbytes += nbytes
                while self.nbytes > self.max_bytes and self.items:
                    _, item = self.items.popitem(last=False)
                    self.nbytes -= item[1]
                    freed.append(item)
        del freed
        return value

    def drop_map(self, map_key):
        """Forget every entry of one map."""
        freed = []
        with self.lock:
            for key in [k for k in list(self.items) if k[0] == map_key]:
                item = self.items.pop(key, None)
                if item is not None:
                    self.nbytes -= item[1]
                    freed.append(item)
        del freed

    def clear(self):
        """Forget everything."""
        with self.lock:
            freed = list(self.items.values())
            self.items.clear()
            self.nbytes = 0
        del freed


#: What planning keeps between calls beyond the masks and bitsets (see the module docstring).
MEMO = ByteLRU(MEMO_BYTES)
