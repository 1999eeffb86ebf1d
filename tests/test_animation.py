"""safenav.teaching.animation: the search history, the animation on a shared frame clock, GIF export."""

import numpy as np
import pytest

import safenav as sn
from safenav.errors import InvalidOptionError
from safenav.teaching import animation as animation

GRID = sn.Grid.from_codes([[-1, 0, 0, 0, 0],
                           [0, 0, 0, 0, 0],
                           [0, 0, 1, 1, 0],
                           [0, 0, 0, 0, 0],
                           [0, 0, 0, 0, -2]])


def test_history_matches_the_step_through():
    h = animation.search_history(GRID)
    steps = list(sn.teaching.PaperSearch(GRID))
    assert h.n == len(steps) == h.result.expanded
    assert h.picks.tolist() == [list(s.node) for s in steps]
    for s in steps:
        state = h.state(s.k)
        assert state[s.node] == animation.CLOSED
        assert sorted(map(tuple, np.argwhere(state == animation.OPEN).tolist())) == \
            sorted(e.node for e in sn.teaching.PaperSearch(GRID).run()[s.k - 1].open)
        assert (state[GRID.occupied] == animation.OBSTACLE).all()
    assert h.state(0)[GRID.start] == animation.OPEN and (h.state(0) == animation.OPEN).sum() == 1
    assert np.array_equal(h.state(10**6), h.state(h.n))
    assert h.result.path.tolist() == sn.astar(GRID).path.tolist()


def test_side_by_side_on_one_frame_clock():
    anim = sn.teaching.animate_search(GRID, layers=(0, 1), max_frames=4, hold=2)
    classical, safe = anim.histories
    assert not classical.grid.virtual.any() and safe.grid.virtual.any()
    n = max(classical.n, safe.n)
    assert anim.frame_picks[0] == 0 and anim.frame_picks[-3:] == [n, n, n]
    assert anim.frame_picks == sorted(anim.frame_picks) and len(anim.frame_picks) <= 4 + 2
    fig = anim.figure
    assert len(fig.axes) == 2
    assert anim.frame(1) is fig
    k = anim.frame_picks[1]
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0].startswith("classical A*") and titles[1].startswith("safe A*, k = 1")
    assert all(f"pick {min(k, h.n)} of {h.n}" in t or "path" in t for t, h in zip(titles, anim.histories, strict=False))
    anim.frame(-1)
    assert all("path" in ax.get_title() for ax in fig.axes)
    html = anim._repr_html_()
    assert html.count("data:image/png;base64") == len(anim.frame_picks)


def test_no_path_panel_and_options():
    wall = sn.Grid.from_codes([[0, 0, 1, 0, 0], [-1, 0, 1, 0, -2], [0, 0, 0, 0, 0]])
    anim = sn.teaching.animate_search(wall, layers=(0, 1), max_frames=3, hold=0, titles=["a", "b"])
    anim.frame(-1)
    with pytest.raises(InvalidOptionError, match="out of range"):
        anim.frame(len(anim.frame_picks))
    assert "no path" in anim.figure.axes[1].get_title() and not anim.histories[1].result.found
    one = sn.teaching.animate_search(wall, stride=1, hold=0)
    assert one.frame_picks == list(range(one.histories[0].n + 1))
    for bad in ({"max_frames": 0}, {"stride": 0}, {"dpi": -1}, {"hold": -1}, {"interval": 1.5},
                {"titles": ["only one"], "layers": (0, 1)}, {"layers": ()}):
        with pytest.raises(InvalidOptionError):
            sn.teaching.animate_search(wall, **bad)
    with pytest.raises(TypeError):
        sn.teaching.animate_search(wall.codes())


def test_options_of_the_wrong_type_are_type_errors(tmp_path):
    wall = sn.Grid.from_codes([[-1, 0, 1, 0, -2], [0, 0, 0, 0, 0]])
    for bad in ({"max_frames": "40"}, {"hold": None}, {"size": "big"}, {"size": 3.2}, {"titles": "ab"}):
        with pytest.raises(TypeError):
            sn.teaching.animate_search(wall, **bad)
    for bad in ({"size": (0, 3)}, {"weight": 3}, {"weight": 3, "algorithm": ("astar", "greedy")}):
        with pytest.raises(InvalidOptionError):              # a weight no panel uses is not ignored
            sn.teaching.animate_search(wall, **bad)
    anim = sn.teaching.animate_search(wall, max_frames=2.0, hold=0, dpi=20)   # a whole float is fine
    assert anim.frame_picks == [0, anim.histories[0].n]
    with pytest.raises(TypeError):
        anim.frame("last")
    with pytest.raises(TypeError):
        anim.histories[0].state("2")
    with pytest.raises(TypeError):
        sn.teaching.save_animation(anim, tmp_path / "a.gif", fps="10")
    for bad in ({"fps": 0}, {"dpi": 0}):
        with pytest.raises(InvalidOptionError):
            sn.teaching.save_animation(anim, tmp_path / "a.gif", **bad)
    with pytest.raises(InvalidOptionError, match="does not exist"):
        sn.teaching.save_animation(anim, tmp_path / "no" / "a.gif")
    assert not list(tmp_path.iterdir())


def test_save_gif(tmp_path):
    from PIL import Image

    anim = sn.teaching.animate_search(GRID, layers=(0, 1), max_frames=4, hold=0, dpi=40)
    out = sn.teaching.save_animation(anim, tmp_path / "search.gif")
    with Image.open(out) as im:
        assert im.format == "GIF" and 2 <= im.n_frames <= len(anim.frame_picks)
        assert im.size == (round(6.4 * 40), round(3.4 * 40))
    page = sn.teaching.save_animation(anim, tmp_path / "search.html")
    assert "<script" in page.read_text()
    with pytest.raises(InvalidOptionError, match=r"\.gif"):
        sn.teaching.save_animation(anim, tmp_path / "search.mp4")
    with pytest.raises(TypeError):
        sn.teaching.save_animation("not an animation", tmp_path / "x.gif")


def test_jshtml_is_reproducible():
    import safenav as sn

    g = sn.Grid.from_codes([[-1, 0, 0, 0], [0, 1, 1, 0], [0, 0, 0, -2]])
    a = sn.teaching.animate_search(g, max_frames=4).to_jshtml()
    b = sn.teaching.animate_search(g, max_frames=4).to_jshtml()
    assert a == b and "_anim_img" in a


def test_algorithm_panels_with_honest_labels():
    anim = sn.teaching.animate_search(GRID, algorithm=("astar", "dijkstra", "weighted_astar", "greedy",
                                              "bidirectional"), weight=3, max_frames=3, hold=0)
    labels = [h.label for h in anim.histories]
    assert labels == ["A* (shortest)", "Dijkstra (shortest)",
                      "weighted A* (w = 3, not always shortest)",
                      "greedy best-first (not always shortest)", "bidirectional A* (shortest)"]
    titles = [ax.get_title() for ax in anim.figure.axes]
    assert all(t.startswith(label) for t, label in zip(titles, labels, strict=True))
    n = {h.label.split(" (")[0]: h.n for h in anim.histories}
    assert n["A*"] <= n["Dijkstra"]
    best = anim.histories[0].result.cost
    assert anim.histories[1].result.cost == best == anim.histories[4].result.cost
    bi = anim.histories[4]
    state = bi.state(bi.n)
    assert (state == animation.CLOSED_BACKWARD).sum() == bi.backward.sum() > 0
    assert state[GRID.goal] == animation.CLOSED_BACKWARD
    with pytest.raises(InvalidOptionError, match="algorithm"):
        sn.teaching.animate_search(GRID, algorithm="bfs")


def test_history_honours_the_diagonal_policy():
    corner = sn.Grid.from_codes([[-1, 1], [1, -2]])
    assert animation.search_history(corner, diagonal="always").result.found
    assert not animation.search_history(corner, diagonal="if_one_free").result.found
    assert not animation.search_history(corner).result.found
