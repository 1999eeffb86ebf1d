"""Every call written in the docs uses keywords the function really has.

A renamed keyword (``inflate(radius=)`` became ``radius_m=``) must not survive in a
docstring, the README, a notebook or a lab, where nothing would run it.  Scans the
package sources, README.md and every notebook for calls ``name(...)`` of the package's
public functions and classes and checks each ``keyword=`` against the signature.
CHANGELOG.md is left out: it names the old keywords on purpose.
"""

import inspect
import json
import re
from pathlib import Path

import pytest

import safenav as sn

ROOT = Path(__file__).resolve().parents[1]


def _forwarded_keywords():
    """Where a public function's ``**kwargs`` go: the keywords they may carry, by function name.

    A function with ``**kwargs`` that is not listed here fails the scan (test below), so a
    renamed keyword cannot hide behind ``**kwargs``.
    """
    from safenav.maps.formats import codes as codes_format
    from safenav.maps.formats import image, movingai, npy, ros

    def names(*funcs):
        return {p.name for f in funcs for p in inspect.signature(f).parameters.values()
                if p.kind is p.KEYWORD_ONLY}

    return {
        "load_map": names(codes_format.read_codes, image.read_image, movingai.read_movingai, npy.read_npy,
                          ros.read_ros),
        "save_map": names(codes_format.write_codes, image.write_image, movingai.write_movingai, npy.write_npy,
                          ros.write_ros),
        "style": set(),  # rcParams names have dots: they cannot be written as keywords
    }


FORWARDED = _forwarded_keywords()


def _public_callables():
    out = {}
    for name in sn.__all__:
        obj = getattr(sn, name)
        if callable(obj) and not isinstance(obj, type(sn)) and not isinstance(obj, type):
            params = inspect.signature(obj).parameters.values()
            names = {p.name for p in params if p.kind is not p.VAR_KEYWORD}
            if any(p.kind is p.VAR_KEYWORD for p in params):
                names |= FORWARDED[name]  # KeyError: a new **kwargs function needs its entry
            out[name] = names
        elif isinstance(obj, type) and not issubclass(obj, Exception):
            out[name] = {p.name for p in inspect.signature(obj).parameters.values()}
    return out


def _texts():
    for f in sorted((ROOT / "safenav").rglob("*.py")):
        yield f.relative_to(ROOT).as_posix(), f.read_text()
    yield "README.md", (ROOT / "README.md").read_text()
    for f in sorted((ROOT / "notebooks").rglob("*.ipynb")):
        if ".ipynb_checkpoints" in f.parts:
            continue
        nb = json.loads(f.read_text())
        for i, cell in enumerate(nb["cells"]):
            yield f"{f.relative_to(ROOT).as_posix()} cell {i}", "".join(cell["source"])


def _keywords(text, start):
    """Keyword names at depth 1 of the call whose ``(`` is at ``start``; None if unclosed."""
    depth, i, names, token_start = 0, start, [], start + 1
    while i < len(text):
        ch = text[i]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth == 0:
                break
        elif ch == "=" and depth == 1 and text[i + 1:i + 2] != "=" and text[i - 1] not in "=!<>":
            m = re.fullmatch(r"\s*(\w+)\s*", text[token_start:i])  # `, name=` only, not prose
            if m and text[start:i].count('"') % 2 == 0:  # not inside a "string" (a title's `r = `)
                names.append(m.group(1))
        if ch in ",(" and depth == 1:
            token_start = i + 1
        i += 1
    return names if depth == 0 else None


CALLABLES = _public_callables()
CALL = re.compile(r"(?<![\w.])(?<!def )(?:sn\.|safenav\.)?(" + "|".join(sorted(CALLABLES, key=len, reverse=True))
                  + r")\(")


def test_the_scan_sees_the_calls_it_checks():
    # the scanner finds keywords in a call spread over lines, and ignores == and nested calls
    text = 'sn.inflate(grid,\n   layers=2, metric=f(a=1) == b, "pass radius= here")'
    m = CALL.search(text)
    assert m.group(1) == "inflate" and _keywords(text, m.end() - 1) == ["layers", "metric"]
    assert "inflate" in CALLABLES and "radius_m" in CALLABLES["inflate"]
    assert "radius" not in CALLABLES["inflate"]  # the deprecated name is not a real keyword
    assert "threshold" in CALLABLES["load_map"] and "virtual" in CALLABLES["save_map"]
    assert "Planner" in CALLABLES and "method" in CALLABLES["Planner"]


def test_every_kwargs_function_says_where_its_keywords_go():
    for name in sn.__all__:
        obj = getattr(sn, name)
        if callable(obj) and not isinstance(obj, type):
            params = inspect.signature(obj).parameters.values()
            if any(p.kind is p.VAR_KEYWORD for p in params):
                assert name in FORWARDED, f"sn.{name} takes **kwargs: list the keywords it forwards"


@pytest.mark.parametrize(("where", "text"), list(_texts()), ids=lambda v: v if len(v) < 80 else "")
def test_documented_calls_use_real_keywords(where, text):
    bad = []
    for m in CALL.finditer(text):
        name = m.group(1)
        kws = _keywords(text, m.end() - 1)
        for kw in kws or ():
            if kw not in CALLABLES[name]:
                line = text.count("\n", 0, m.start()) + 1
                bad.append(f"{where}:{line}: {name}(... {kw}=...) but {name} takes {sorted(CALLABLES[name])}")
    assert not bad, "\n".join(bad)
