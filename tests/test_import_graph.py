"""The import graph of safenav has no circle, function-level imports included.

import-linter's layers contract (pyproject.toml, `lint-imports` in CI) says that no wing imports a
wing above it; this test adds that no module reaches itself through any chain of imports, inside a
wing too (grimp, which import-linter is built on, counts imports inside functions).
"""

import sys

import pytest

grimp = pytest.importorskip("grimp")


def _cycles(adj):
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in adj[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 10_000))
    try:
        for v in adj:
            if v not in index:
                visit(v)
    finally:
        sys.setrecursionlimit(limit)
    return out


def test_the_finder_sees_a_circle():
    assert _cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [["a", "b", "c"]]
    assert _cycles({"a": ["b"], "b": [], "c": ["a"]}) == []


def test_no_module_imports_itself_through_a_chain():
    graph = grimp.build_graph("safenav")
    modules = sorted(m for m in graph.modules if m.startswith("safenav"))
    adj = {m: sorted(x for x in graph.find_modules_directly_imported_by(m) if x.startswith("safenav"))
           for m in modules}
    assert len(modules) > 50
    assert _cycles(adj) == []
