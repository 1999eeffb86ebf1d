"""Command line: ``python -m safenav {reproduce,figures,plan}`` (also ``safenav ...``).

Examples
--------
::

    python -m safenav reproduce              # notebooks, figures and tables
    python -m safenav figures                # figures and tables only
    python -m safenav plan data/paper_env.txt --layers 2 --out k2.png
"""

import argparse
import sys
from pathlib import Path

__all__ = ["main", "build_parser"]


def _cell(text):
    try:
        r, c = (int(v) for v in text.replace(" ", "").split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROW,COL, got {text!r}") from None
    return (r, c)


def build_parser():
    """The argument parser of ``python -m safenav``."""
    p = argparse.ArgumentParser(
        prog="safenav", description="Safe navigation with A* and virtual obstacles: "
        "reproduce the paper's figures, or plan on a map.")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("reproduce", help="execute every numbered notebook in place, then write "
                       "every figure (figures/) and table (data/)")
    r.add_argument("--timeout", type=float, default=600, help="seconds per notebook cell")
    r.add_argument("--no-figures", action="store_true", help="only execute the notebooks")
    sub.add_parser("figures", help="write every figure (figures/) and table (data/)")
    q = sub.add_parser("plan", help="plan on a map file and write a figure")
    q.add_argument("map", type=Path, help="a map file (.txt codes, .map, .yaml, .png, .npy)")
    q.add_argument("--layers", type=int, default=1, help="rings of virtual obstacles (default 1)")
    q.add_argument("--start", type=_cell, help="ROW,COL (default: the map's -1 cell)")
    q.add_argument("--goal", type=_cell, help="ROW,COL (default: the map's -2 cell)")
    q.add_argument("--on-virtual", choices=("raise", "escape"), default="raise",
                   help="a start or goal inside the rings: refuse (default) or let the path "
                   "leave/enter through them")
    q.add_argument("--resolution", type=float, help="metres per cell (overrides the file)")
    q.add_argument("--out", type=Path, help="figure file (.png, .pdf or .svg; no suffix: both "
                   ".pdf and .png); default <map>_k<layers>.png in the current folder")
    return p


def _plan(args):
    import safenav as sn
    from safenav import plotting

    grid = sn.load_map(args.map, resolution=args.resolution)
    grid = grid.with_endpoints(args.start, args.goal)
    inflated = sn.inflate(grid, layers=args.layers)
    plan = sn.astar(inflated, on_virtual=args.on_virtual)
    print(f"{args.map.name}: {grid.shape[0]} x {grid.shape[1]} cells, {args.layers} ring(s), "
          f"{int(inflated.virtual.sum())} virtual cells")
    print(plan.message)
    if plan.found:
        c = sn.clearance(grid, plan.path)
        print(f"clearance: min {c.min:.3g} cells ({c.min_m:.3g} m), mean {c.mean:.3g} cells")
    out = args.out or Path(f"{args.map.stem}_k{args.layers}.png")
    label = "classical A*" if args.layers == 0 else f"safe A*, k = {args.layers}"
    with plotting.style():
        fig = plotting.plot_grid(inflated, [plan], labels=[label], mark_min=True,
                                 title=f"{args.map.name}, k = {args.layers}")
    formats = (out.suffix[1:].lower(),) if out.suffix else ("pdf", "png")
    for path in plotting.save_figure(fig, out.stem, directory=out.parent, formats=formats):
        print(f"wrote {path}")
    return 0 if plan.found else 1


def main(argv=None):
    """Entry point; returns the exit status.

    0 on success; 1 when ``plan`` finds no path or a notebook fails; 2 for a
    bad map or query.
    """
    args = build_parser().parse_args(argv)
    from safenav.errors import SafenavError
    from safenav.reproduce import NotebookFailed

    try:
        if args.command == "plan":
            return _plan(args)
        from safenav.reproduce import reproduce

        notebooks = args.command == "reproduce"
        figures = not (notebooks and args.no_figures)
        result = reproduce(notebooks=notebooks, figures=figures,
                           timeout=getattr(args, "timeout", 600), progress=print)
        for path in result["files"]:
            print(f"wrote {path}")
        return 0
    except SafenavError as exc:
        print(f"safenav: error: {exc}", file=sys.stderr)
        return 2
    except NotebookFailed as exc:
        print(f"safenav: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
