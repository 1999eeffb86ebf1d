#!/usr/bin/env python
"""How long the explorer takes to redraw, on the paper's 50x50 map and a 512x512 Moving AI map.

Usage::

    python benchmarks/bench_explorer.py [--repeats 15] [--map street/Berlin_0_512.map] [--out FILE]

``--out`` also writes the medians as a markdown table (``bench_planners.py --out`` includes
``benchmarks/RESULTS-explorer.md`` in ``RESULTS.md`` when it exists).

For every map, medians over ``--repeats`` redraws (numba compiled and caches warm first) of:

* ``compute``: :meth:`ExplorerModel.compute` (inflate, plan with the paper's A*, path numbers,
  body clearance, collision), the slider cycling through its values;
* ``artists``: :meth:`ExplorerPlot.show`, the image and lines updated in place;
* ``widget``: a slider change through the widget (compute + artists + readout), as a user moves it;
* ``click``: a new start (the classical path and the inflation limits are recomputed too);
* ``agg draw``: ``fig.canvas.draw()``, the rendering ipympl does in the kernel for each frame;
* peer ``new figure``: the old static :func:`safenav.interactive.widgets.explore` (plan + a new figure),
  rendered too, measured in the same run: the ratio ``new figure / (widget + agg draw)``.

The 512x512 map is the first map of ``--map`` found in ``../shared/movingai``
(``$SAFENAV_SHARED_DIR``), queried with its scenario file's longest row; absent, it is skipped.
The goal: ``compute`` well under 100 ms on 50x50, a whole redraw under 0.5 s on 512x512.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _movingai

import safenav as sn
from safenav.interactive import widgets as widgets
from safenav.interactive.view import ExplorerModel, ExplorerPlot


def _median_ms(fn, repeats):
    times = []
    for i in range(repeats):
        t = time.perf_counter()
        fn(i)
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def bench(name, grid, repeats, amounts):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    model = ExplorerModel(grid)
    view = ExplorerPlot()
    FigureCanvasAgg(view.fig)             # render with Agg, as ipympl does in the kernel
    shapes = [("rings", a) for a in amounts] + [("disc", amounts[-1]), ("soft", 2 * amounts[-1])]
    for shape, a in shapes:               # warm up: numba, caches, fonts
        view.show(model.compute(shape=shape, amount=a), model)
    view.fig.canvas.draw()
    ex = widgets.explorer(grid, interactive=False)
    ex.canvas = None
    ex.controls["plot"].outputs = ()
    rows = {}
    snaps = {}

    def compute(i):
        shape, a = shapes[i % len(shapes)]
        snaps[i] = model.compute(shape=shape, amount=a)

    rows["compute"] = _median_ms(compute, repeats)
    rows["artists"] = _median_ms(lambda i: view.show(snaps[i], model), repeats)
    rows["agg draw"] = _median_ms(lambda i: (view.show(snaps[i], model), view.fig.canvas.draw()), repeats) \
        - rows["artists"]

    # the widget without a front end: turn off the image fallback's PNG encoding
    ex.update_plot = None
    slider = ex.controls["inflation"]

    def widget(i):
        slider.value = amounts[i % len(amounts)] if slider.value != amounts[i % len(amounts)] \
            else amounts[(i + 1) % len(amounts)]
    ex.controls["plot"] = _NoOutput()
    rows["widget"] = _median_ms(widget, repeats)

    free = list(zip(*grid.free.nonzero(), strict=False))
    step = max(1, len(free) // (repeats + 1))
    cells = [tuple(int(v) for v in free[j * step]) for j in range(repeats)]
    slider.value = 0

    def click(i):
        try:
            ex.place(cells[i], "start")
        except sn.InvalidQueryError:
            pass
    rows["click"] = _median_ms(click, repeats)

    def peer(i):
        fig, _ = widgets.explore(grid, amounts[i % len(amounts)], units="cells")
        FigureCanvasAgg(fig).draw()
    rows["new figure (peer)"] = _median_ms(peer, max(3, repeats // 3))
    redraw = rows["widget"] + rows["agg draw"]
    print(f"\n{name}: {grid.shape[0]}x{grid.shape[1]}, start {grid.start}, goal {grid.goal}, "
          f"{repeats} repeats (medians)")
    for k, v in rows.items():
        print(f"  {k:<20} {v:8.1f} ms")
    print(f"  {'redraw (widget+agg)':<20} {redraw:8.1f} ms   peer/redraw = {rows['new figure (peer)'] / redraw:.1f}x")
    return rows


class _NoOutput:
    """Stands in for the Output widget so that the benchmark does not time PNG encoding."""

    outputs = ()

    def append_display_data(self, _):
        pass


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--map", default="street/Berlin_0_512.map")
    ap.add_argument("--out", type=Path, default=None, help="also write a markdown table here")
    args = ap.parse_args(argv)
    results = _run(args)
    if args.out is not None:
        write_markdown(results, args)
    return results


def write_markdown(results, args):
    """The medians of every map as one markdown table in ``args.out``."""
    import os

    names = list(results)
    keys = list(results[names[0]])
    lines = ["## Explorer redraw\n",
             f"Command: `python benchmarks/bench_explorer.py --repeats {args.repeats}`; medians in ms, "
             f"load average {os.getloadavg()[0]:.2f} at the end.\n",
             "| step | " + " | ".join(names) + " |", "|---|" + "---:|" * len(names)]
    for k in keys:
        lines.append(f"| {k} | " + " | ".join(f"{results[n][k]:.1f}" for n in names) + " |")
    lines.append("| redraw (widget + agg draw) | "
                 + " | ".join(f"{results[n]['widget'] + results[n]['agg draw']:.1f}" for n in names) + " |")
    args.out.write_text("\n".join(lines) + "\n")


def _run(args):
    results = {"paper 50x50": bench("paper environment", sn.paper.paper_grid(), args.repeats,
                                    [0, 1, 2, 3, 4])}
    d = _movingai.movingai_dir()        # ../shared/movingai or $SAFENAV_SHARED_DIR/movingai
    path = d / args.map if d is not None else None
    if path is None or not path.is_file():
        print(f"\nMoving AI map {args.map} not found (../shared/movingai): 512x512 part skipped")
        return results
    grid = sn.load_map(path)
    scens = sn.load_scenarios(path.with_name(path.name + ".scen"))
    longest = max(scens, key=lambda s: s.optimal_length)
    grid = grid.with_endpoints(tuple(longest.start), tuple(longest.goal))
    results[path.name] = bench(path.name, grid, args.repeats, [0, 1, 2, 3, 4])
    return results


if __name__ == "__main__":
    main()
