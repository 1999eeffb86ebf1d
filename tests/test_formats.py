"""Tests of safenav.maps.formats: every reader and writer, the real Moving AI files, fuzzing."""

import io
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

import safenav as sn
from conftest import movingai_location, movingai_or_skip
from safenav.errors import InvalidGridError, InvalidOptionError, MapFormatError
from safenav.maps.formats import SUFFIXES, Scenario, load_map, load_scenarios, save_map, save_scenarios

MOVINGAI = movingai_location()

TINY_MAP = "type octile\nheight 3\nwidth 4\nmap\n.@..\nG.TS\nOW..\n"
TINY_OCC = [[0, 1, 0, 0], [0, 0, 1, 0], [1, 1, 0, 0]]
ROS_YAML = ("image: {image}\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\nnegate: {negate}\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")


def write(path, content):
    """Write str (as UTF-8, newlines untouched) or bytes to ``path``; return the path."""
    path.write_bytes(content.encode() if isinstance(content, str) else content)
    return path


def png_bytes(array, fmt="PNG"):
    buf = io.BytesIO()
    Image.fromarray(np.asarray(array, dtype=np.uint8)).save(buf, format=fmt)
    return buf.getvalue()


def assert_error(exc_info, path, line=None, *words):
    """The MapFormatError names the file, the line (if given) and each word."""
    exc = exc_info.value
    assert isinstance(exc, MapFormatError)
    assert str(path) in str(exc)
    assert exc.path == str(path)
    if line is not None:
        assert exc.line == line, str(exc)
        assert f"line {line}" in str(exc)
    for word in words:
        assert word in str(exc), str(exc)


@pytest.fixture
def coded():
    """A tiny grid with every code, a resolution and an origin."""
    return sn.Grid.from_codes([[-1, 0, 1, 0], [2, 2, 1, 0], [0, 0, 0, -2]],
                              resolution=0.05, origin=(-1.5, 2.0, 0.0))


# ---------------------------------------------------------------- dispatch

def test_exports_and_lazy_import():
    assert sn.load_map is load_map and sn.save_map is save_map
    assert sn.load_scenarios is load_scenarios and sn.maps.Scenario is Scenario
    import safenav.maps.formats as f
    assert set(f.__all__) >= {"load_map", "save_map", "load_scenarios", "Scenario"}
    assert set(SUFFIXES) == {".map", ".yaml", ".yml", ".png", ".pgm", ".npy", ".txt", ".csv",
                             ".codes", ".bmp", ".gif", ".jpeg", ".jpg", ".ppm", ".tif", ".tiff", ".webp"}


@pytest.mark.parametrize("name", ["m.xyz", "m", "m.map.bak"])
def test_unknown_suffix(tmp_path, name):
    p = write(tmp_path / name, "x")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, "unknown map format", ".map", ".yaml", ".png", ".npy", ".txt")
    with pytest.raises(MapFormatError) as e:
        save_map(sn.Grid([[0]]), p)
    assert_error(e, p, None, "unknown map format")


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_missing_file_is_map_format_error(tmp_path, suffix):
    p = tmp_path / f"absent{suffix}"
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, "file not found")
    assert not isinstance(e.value, FileNotFoundError)


def test_missing_scenario_file(tmp_path):
    with pytest.raises(MapFormatError) as e:
        load_scenarios(tmp_path / "absent.scen")
    assert_error(e, tmp_path / "absent.scen", None, "file not found")


def test_directory_is_map_format_error(tmp_path):
    d = tmp_path / "dir.map"
    d.mkdir()
    with pytest.raises(MapFormatError) as e:
        load_map(d)
    assert_error(e, d, None, "directory")


def test_str_paths_suffix_case_and_name(tmp_path):
    p = write(tmp_path / "Tiny.MAP", TINY_MAP)
    g = load_map(str(p))
    assert g.name == "Tiny.MAP" and g.occupied.astype(int).tolist() == TINY_OCC
    assert load_map(p) == g


def test_relative_path_is_relative_to_cwd(tmp_path, monkeypatch):
    write(tmp_path / "tiny.map", TINY_MAP)
    monkeypatch.chdir(tmp_path)
    assert load_map("tiny.map").occupied.astype(int).tolist() == TINY_OCC


def test_resolution_override(tmp_path, coded):
    p = save_map(coded, tmp_path / "m.txt")
    assert load_map(p).resolution == 0.05
    assert load_map(p, resolution=0.25).resolution == 0.25
    write(tmp_path / "tiny.map", TINY_MAP)
    assert load_map(tmp_path / "tiny.map", resolution=0.1).resolution == 0.1
    with pytest.raises(InvalidGridError):
        load_map(tmp_path / "tiny.map", resolution=-1)


def test_options_reach_the_reader_and_bad_options(tmp_path):
    p = write(tmp_path / "m.png", png_bytes([[0, 100, 200]]))
    assert load_map(p).occupied.tolist() == [[True, True, False]]
    assert load_map(p, threshold=50).occupied.tolist() == [[True, False, False]]
    with pytest.raises(TypeError):
        load_map(p, unknown="free")
    with pytest.raises(TypeError, match="threshold"):
        load_map(p, threshold="dark")
    with pytest.raises(InvalidOptionError, match="threshold"):
        load_map(p, threshold=300)


def test_save_map_needs_a_grid(tmp_path):
    with pytest.raises(TypeError):
        save_map([[0, 1]], tmp_path / "m.txt")


def test_save_map_returns_path(tmp_path, coded):
    assert save_map(coded, str(tmp_path / "m.codes")) == tmp_path / "m.codes"


# ---------------------------------------------------------------- Moving AI

def test_movingai_tiny(tmp_path):
    g = load_map(write(tmp_path / "tiny.map", TINY_MAP))
    assert g.occupied.astype(int).tolist() == TINY_OCC
    assert not g.virtual.any() and g.start is None and g.goal is None
    assert g.resolution == 1.0 and g.name == "tiny.map"


@pytest.mark.parametrize("text", [
    TINY_MAP.replace("\n", "\r\n"),
    TINY_MAP.rstrip("\n"),
    TINY_MAP.replace("\n", "\r\n").rstrip("\r\n"),
    TINY_MAP + "\n\n  \n",
    TINY_MAP.replace("height 3\nwidth 4", "width 4\nheight 3"),
    TINY_MAP.replace("type octile", "type  octile  ").replace("height 3", "height\t3"),
])
def test_movingai_line_ending_variants(tmp_path, text):
    g = load_map(write(tmp_path / "v.map", text))
    assert g.occupied.astype(int).tolist() == TINY_OCC


def test_movingai_round_trip(tmp_path):
    g = sn.Grid([[0, 1, 1], [0, 0, 1]])
    p = save_map(g, tmp_path / "out.map")
    assert p.read_bytes() == b"type octile\nheight 2\nwidth 3\nmap\n.@@\n..@\n"
    back = load_map(p)
    assert back == g and back.name == "out.map"


def test_movingai_write_drops_endpoints_and_refuses_virtual(tmp_path, coded):
    with pytest.raises(MapFormatError) as e:
        save_map(coded, tmp_path / "v.map")
    assert_error(e, tmp_path / "v.map", None, "virtual", "virtual='free'")
    assert not (tmp_path / "v.map").exists()
    back = load_map(save_map(coded, tmp_path / "f.map", virtual="free"))
    assert back.occupied.tolist() == coded.occupied.tolist()
    assert back.start is None and back.goal is None and not back.virtual.any()
    back = load_map(save_map(coded, tmp_path / "o.map", virtual="occupied"))
    assert back.occupied.tolist() == coded.blocked.tolist()
    with pytest.raises(InvalidOptionError, match="virtual"):
        save_map(coded, tmp_path / "x.map", virtual="maybe")


# (text, line, words): every malformed .map, with the line the error must name
MAP_ERRORS = [
    ("", 1, ["type octile", "empty"]),
    ("type octagon\nheight 1\nwidth 1\nmap\n.\n", 1, ["type octile", "octagon"]),
    ("height 1\nwidth 1\nmap\n.\n", 1, ["type octile"]),
    ("type octile\n", 2, ["height"]),
    ("type octile\nheigth 1\nwidth 1\nmap\n.\n", 2, ["height", "heigth"]),
    ("type octile\nheight x\nwidth 1\nmap\n.\n", 2, ["positive integer", "'x'"]),
    ("type octile\nheight 1.5\nwidth 1\nmap\n.\n", 2, ["positive integer"]),
    ("type octile\nheight 0\nwidth 1\nmap\n", 2, ["positive integer"]),
    ("type octile\nheight 1\nwidth -3\nmap\n.\n", 3, ["width", "positive integer"]),
    ("type octile\nheight 1\nheight 1\nmap\n.\n", 3, ["width"]),
    ("type octile\nheight 1\nwidth 1\n.\n", 4, ["'map'"]),
    ("type octile\nheight 1\nwidth 1\n", 4, ["'map'", "ends"]),
    ("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6, ["2 characters", "expected 3"]),
    ("type octile\nheight 2\nwidth 3\nmap\n....\n...\n", 5, ["4 characters", "expected 3"]),
    ("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n", 6, ["'x'", "column 2"]),
    ("type octile\nheight 1\nwidth 3\nmap\n..\x00\n", 5, ["'\\x00'", "column 3"]),
    ("type octile\nheight 3\nwidth 3\nmap\n...\n...\n", 7, ["2 of the 3 rows", "truncated"]),
    ("type octile\nheight 3\nwidth 3\nmap\n", 5, ["0 of the 3 rows"]),
    ("type octile\nheight 1\nwidth 3\nmap\n...\n...\n", 6, ["extra row"]),
    ("type octile\nheight 1\nwidth 3\nmap\n...\n\n\n@@@\n", 8, ["extra row"]),
]


@pytest.mark.parametrize(("text", "line", "words"), MAP_ERRORS)
def test_movingai_errors(tmp_path, text, line, words):
    p = write(tmp_path / "bad.map", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, line, *words)


def test_movingai_crlf_errors_count_lines(tmp_path):
    text = "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n...\r\n.?.\r\n"
    p = write(tmp_path / "bad.map", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 6, "'?'", "column 2")


@pytest.mark.parametrize(("h", "w"), [(10**9, 10**9), (10**6, 10**7), (10**400, 1)],
                         ids=["1e9x1e9", "1e6x1e7", "1e400x1"])
def test_movingai_absurd_header_refused_up_front(tmp_path, h, w):
    p = write(tmp_path / "huge.map", f"type octile\nheight {h}\nwidth {w}\nmap\n...\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    shown = "about 10^400" if h > 10**30 else f"{h:,}"
    assert_error(e, p, 3, "ceiling of 50,000,000 cells", "max_cells=", f"{shown} x {w:,}")


def test_movingai_too_many_digits(tmp_path):
    p = write(tmp_path / "huge.map", f"type octile\nheight {'9' * 5000}\nwidth 1\nmap\n.\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 2)


# ---------------------------------------------------------------- scenarios

SCEN = ("version 1\n"
        "0\tarena2.map\t281\t209\t99\t159\t101\t162\t3.82842712\n"
        "1\tarena2.map\t281\t209\t0\t0\t280\t208\t400.5\n")


def test_scenarios_tiny(tmp_path):
    s = load_scenarios(write(tmp_path / "a.scen", SCEN))
    assert s == [Scenario(0, "arena2.map", 281, 209, (159, 99), (162, 101), 3.82842712),
                 Scenario(1, "arena2.map", 281, 209, (0, 0), (208, 280), 400.5)]
    assert isinstance(s[0].bucket, int) and isinstance(s[0].optimal_length, float)
    with pytest.raises(AttributeError):
        s[0].bucket = 3


@pytest.mark.parametrize("text", [
    SCEN.replace("version 1\n", "version 1.0\n"),
    SCEN.replace("\n", "\r\n"),
    SCEN.rstrip("\n") + "\n\n",
    SCEN.replace("\t", " "),
])
def test_scenarios_variants(tmp_path, text):
    assert len(load_scenarios(write(tmp_path / "a.scen", text))) == 2


def test_scenarios_round_trip(tmp_path):
    rows = load_scenarios(write(tmp_path / "a.scen", SCEN))
    p = save_scenarios(rows, tmp_path / "b.scen")
    assert load_scenarios(p) == rows
    assert p.read_text().splitlines()[1] == "0\tarena2.map\t281\t209\t99\t159\t101\t162\t3.82842712"


SCEN_ERRORS = [
    ("", 1, ["version 1"]),
    ("version 2\n", 1, ["version 1", "version 2"]),
    ("0\ta.map\t4\t4\t0\t0\t1\t1\t1.4\n", 1, ["version 1"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\n", 2, ["9 tab-separated fields", "got 8"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\t1\t1\n", 2, ["got 10"]),
    ("version 1\n0\ta.map\t4\tfour\t0\t0\t1\t1\t1.4\n", 2, ["height", "'four'"]),
    ("version 1\n0\ta.map\t4\t4\t0.5\t0\t1\t1\t1.4\n", 2, ["start_x", "integer"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\tlong\n", 2, ["optimal_length"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\tnan\n", 2, ["optimal_length"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\t-1\n", 2, ["optimal_length"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t1\t1\n0\ta.map\t4\t4\t4\t0\t1\t1\t1\n", 3,
     ["start", "outside"]),
    ("version 1\n0\ta.map\t4\t4\t0\t0\t1\t-1\t1\n", 2, ["goal", "outside"]),
    ("version 1\n0\ta.map\t0\t4\t0\t0\t1\t1\t1\n", 2, ["width"]),
]


@pytest.mark.parametrize(("text", "line", "words"), SCEN_ERRORS)
def test_scenario_errors(tmp_path, text, line, words):
    p = write(tmp_path / "bad.scen", text)
    with pytest.raises(MapFormatError) as e:
        load_scenarios(p)
    assert_error(e, p, line, *words)


def test_scenario_not_utf8(tmp_path):
    p = write(tmp_path / "bad.scen", b"version 1\n0\t\xff.map\t4\t4\t0\t0\t1\t1\t1\n")
    with pytest.raises(MapFormatError) as e:
        load_scenarios(p)
    assert_error(e, p, 2, "UTF-8")


# ---------------------------------------------------------------- ROS

def ros_files(tmp_path, pixels, *, image="m.pgm", negate=0, extra="", yaml_name="m.yaml"):
    img = tmp_path / image
    img.parent.mkdir(parents=True, exist_ok=True)
    fmt = "PNG" if image.endswith(".png") else "PPM"
    write(img, png_bytes(pixels, fmt) if not isinstance(pixels, bytes) else pixels)
    return write(tmp_path / yaml_name, ROS_YAML.format(image=image, negate=negate) + extra)


def test_ros_tiny_semantics(tmp_path):
    # 0 -> p=1 occupied; 254 -> p~0 free; 205 -> p=0.196 unknown; 100 -> p=0.61 unknown
    p = ros_files(tmp_path, [[0, 254, 205, 100], [89, 90, 255, 204]])
    g = load_map(p)
    assert g.occupied.astype(int).tolist() == [[1, 0, 1, 1], [1, 1, 0, 1]]
    assert g.resolution == 0.05 and g.origin == (-1.5, 2.0, 0.0) and g.name == "m.yaml"
    free = load_map(p, unknown="free")
    # 89 -> p=0.651 occupied, 90 -> p=0.647 unknown, 204 -> p=0.2 unknown
    assert free.occupied.astype(int).tolist() == [[1, 0, 0, 0], [1, 0, 0, 0]]
    with pytest.raises(InvalidOptionError, match="unknown"):
        load_map(p, unknown="maybe")


def test_ros_negate(tmp_path):
    p = ros_files(tmp_path, [[0, 255, 100]], negate=1)
    assert load_map(p, unknown="free").occupied.tolist() == [[False, True, False]]


def test_ros_modes(tmp_path):
    pixels = [[0, 100, 255, 60]]
    scale = ros_files(tmp_path, pixels, extra="mode: scale\n")
    # scale (ROS 1): 0 -> occ 1.0 > 0.65 -> 100; 100 -> occ 0.608, graded; 255 -> 0; 60 -> 0.765 -> 100
    g = load_map(scale)
    assert g.occupied.tolist() == [[True, False, False, True]]
    assert g.occupancy.tolist() == [[100, int(1 + 98 * (155 / 255 - 0.196) / (0.65 - 0.196)), 0, 100]]
    raw = ros_files(tmp_path, [[0, 100, 66, 255, 10, 101]], extra="mode: raw\n", yaml_name="r.yaml")
    # raw: the value is the occupancy percent (ROS 1: int(v)); above 100 is unknown; only 100 blocks
    r = load_map(raw)
    assert r.occupancy.tolist() == [[0, 100, 66, -1, 10, -1]]
    assert r.occupied.tolist() == [[False, True, False, True, False, True]]
    assert load_map(raw, unknown="free").occupied.tolist() == [[False, True, False, False, False, False]]


def test_ros_rgb_and_alpha(tmp_path):
    rgb = np.array([[[0, 0, 0], [255, 255, 255], [255, 0, 0]]], np.uint8)  # mean of red = 85
    img = tmp_path / "c.png"
    Image.fromarray(rgb).save(img)
    y = write(tmp_path / "c.yaml", ROS_YAML.format(image="c.png", negate=0))
    assert load_map(y).occupied.tolist() == [[True, False, True]]
    rgba = np.array([[[255, 255, 255, 255], [255, 255, 255, 0], [150, 150, 150, 0],
                      [150, 150, 150, 1]]], np.uint8)
    Image.fromarray(rgba).save(img)
    # trinary: alpha is averaged in (map_server): (255*3 + 0)/4 -> occ = 0.25, unknown
    assert load_map(y).occupancy.tolist() == [[0, -1, -1, -1]]
    write(y, ROS_YAML.format(image="c.png", negate=0) + "mode: scale\n")
    # scale, ROS 1: thresholds first; only alpha == 0 makes an in-between value unknown
    assert load_map(y).occupancy.tolist() == [[0, 0, -1, 47]]
    # scale, Nav2: any alpha < 255 is unknown, before the thresholds
    assert load_map(y, rule="nav2").occupancy.tolist() == [[0, -1, -1, -1]]


@pytest.mark.parametrize("suffix", [".yaml", ".yml"])
def test_ros_round_trip(tmp_path, suffix):
    occ = np.array([[1, 0, 0, 1], [0, 0, 1, 0], [1, 1, 0, 0]], bool)
    g = sn.Grid(occ, resolution=0.05, origin=(-1.5, 2.0, 0.0))
    p = save_map(g, tmp_path / f"room{suffix}")
    assert p == tmp_path / f"room{suffix}" and (tmp_path / "room.pgm").is_file()
    with Image.open(tmp_path / "room.pgm") as im:
        assert im.format == "PPM" and im.mode == "L"
        assert sorted(np.unique(np.asarray(im)).tolist()) == [0, 254]
    back = load_map(p)
    assert back == g
    assert back.resolution == 0.05 and back.origin == (-1.5, 2.0, 0.0)
    assert np.array_equal(back.occupied, occ)


@pytest.mark.parametrize(("res", "origin"), [(1e-5, (1e-7, -2.5e20, 3.141592653589793)),
                                        (0.1 + 0.2, (0.0, 0.0, 0.0))])
def test_ros_round_trip_awkward_floats(tmp_path, res, origin):
    g = sn.Grid([[0, 1]], resolution=res, origin=origin)
    back = load_map(save_map(g, tmp_path / "f.yaml"))
    assert back.resolution == res and back.origin == origin


def test_ros_write_virtual_and_endpoints(tmp_path, coded):
    with pytest.raises(MapFormatError) as e:
        save_map(coded, tmp_path / "v.yaml")
    assert_error(e, tmp_path / "v.yaml", None, "virtual")
    back = load_map(save_map(coded, tmp_path / "v.yaml", virtual="free"))
    assert back.occupied.tolist() == coded.occupied.tolist() and back.start is None
    assert back.resolution == 0.05 and back.origin == (-1.5, 2.0, 0.0)


def test_ros_image_relative_to_yaml_not_cwd(tmp_path, monkeypatch):
    maps = tmp_path / "maps"
    p = ros_files(maps, [[0, 254]], image="images/floor.png", yaml_name="floor.yaml")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    assert load_map(p).occupied.tolist() == [[True, False]]
    assert load_map(Path("..") / "maps" / "floor.yaml").occupied.tolist() == [[True, False]]


def test_ros_absolute_image_path(tmp_path):
    img = write(tmp_path / "abs.pgm", png_bytes([[0, 254]], "PPM"))
    sub = tmp_path / "sub"
    sub.mkdir()
    y = write(sub / "m.yaml", ROS_YAML.format(image=str(img), negate=0))
    assert load_map(y).occupied.tolist() == [[True, False]]


YAML_ERRORS = [
    ("- image: m.pgm\n- resolution: 0.05\n", None, ["mapping", "list"]),
    ("", None, ["mapping", "empty"]),
    ("just a string\n", None, ["mapping", "str"]),
    ("image: [unclosed\n", None, ["YAML"]),
    ("image: m.pgm\n\tresolution: 1\n", None, ["YAML"]),
    ("!!python/object:os.system {}\n", None, ["YAML"]),
    ("image: !!python/object/apply:os.system ['true']\nresolution: 0.05\n", None, ["YAML"]),
    ("when: 2001-13-45\n", None, ["YAML"]),
]


@pytest.mark.parametrize(("text", "line", "words"), YAML_ERRORS)
def test_ros_bad_yaml(tmp_path, text, line, words):
    write(tmp_path / "m.pgm", png_bytes([[0]], "PPM"))
    p = write(tmp_path / "m.yaml", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, line, *words)


def test_ros_yaml_syntax_error_names_line(tmp_path):
    p = write(tmp_path / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [1, 2, 3\nnegate: 0\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert e.value.line is not None and e.value.line >= 3


def test_ros_python_tag_never_runs(tmp_path):
    marker = tmp_path / "pwned"
    p = write(tmp_path / "m.yaml", f"image: !!python/object/apply:os.system ['touch {marker}']\n")
    with pytest.raises(MapFormatError):
        load_map(p)
    assert not marker.exists()


@pytest.mark.parametrize("key", ["image", "resolution", "origin", "negate", "occupied_thresh",
                                 "free_thresh"])
def test_ros_missing_key(tmp_path, key):
    write(tmp_path / "m.pgm", png_bytes([[0]], "PPM"))
    text = "".join(ln + "\n" for ln in ROS_YAML.format(image="m.pgm", negate=0).splitlines()
                   if not ln.startswith(key + ":"))
    p = write(tmp_path / "m.yaml", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, repr(key), "missing")


# (key, bad value, line of the key in ROS_YAML + extra)
@pytest.mark.parametrize(("key", "value", "line"), [
    ("image", "[1, 2]", 1), ("image", "''", 1), ("image", "42", 1),
    ("resolution", "fine", 2), ("resolution", "-0.05", 2), ("resolution", "0", 2),
    ("resolution", "true", 2), ("resolution", ".nan", 2),
    ("origin", "[1, 2]", 3), ("origin", "[1, 2, x]", 3), ("origin", "1.0", 3),
    ("origin", "[1, 2, .inf]", 3),
    ("negate", "true", 4), ("negate", "yes please", 4), ("negate", "0.5", 4), ("negate", "'yes'", 4),
    ("occupied_thresh", "1.5", 5), ("occupied_thresh", "-0.1", 5), ("occupied_thresh", "high", 5),
    ("free_thresh", "2", 6), ("free_thresh", "[0.1]", 6),
])
def test_ros_wrong_types(tmp_path, key, value, line):
    write(tmp_path / "m.pgm", png_bytes([[0]], "PPM"))
    lines = ROS_YAML.format(image="m.pgm", negate=0).splitlines()
    lines = [f"{key}: {value}" if ln.startswith(key + ":") else ln for ln in lines]
    p = write(tmp_path / "m.yaml", "\n".join(lines) + "\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, line, repr(key))


def test_ros_bad_mode(tmp_path):
    p = ros_files(tmp_path, [[0]], extra="mode: ternary\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 7, "'mode'", "trinary")


def test_ros_missing_image_names_resolved_path(tmp_path):
    p = write(tmp_path / "m.yaml", ROS_YAML.format(image="gone/m.pgm", negate=0))
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 1, str(tmp_path / "gone" / "m.pgm"), "file not found")


@pytest.mark.parametrize("content", [b"", b"not an image at all", b"P5 4 4 255\n\x00\x00",
                                     png_bytes([[0, 255] * 20] * 20)[:60]])
def test_ros_unreadable_image(tmp_path, content):
    p = ros_files(tmp_path, content)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 1, str(tmp_path / "m.pgm"))


def test_ros_not_utf8(tmp_path):
    p = write(tmp_path / "m.yaml", b"image: m\xff.pgm\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 1, "UTF-8")


# ---------------------------------------------------------------- images

@pytest.mark.parametrize(("fmt", "suffix"), [("PNG", ".png"), ("PPM", ".pgm")])
def test_image_tiny(tmp_path, fmt, suffix):
    p = write(tmp_path / f"m{suffix}", png_bytes([[0, 127, 128], [255, 30, 200]], fmt))
    g = load_map(p)
    assert g.occupied.astype(int).tolist() == [[1, 1, 0], [0, 1, 0]]
    assert g.name == f"m{suffix}" and g.resolution == 1.0 and not g.virtual.any()
    assert load_map(p, threshold=20).occupied.astype(int).tolist() == [[1, 0, 0], [0, 0, 0]]


def test_plain_pgm_and_other_maxval(tmp_path):
    p = write(tmp_path / "plain.pgm", b"P2\n# comment\n3 1\n15\n0 7 15\n")
    assert load_map(p).occupied.tolist() == [[True, True, False]]   # 7/15*255 = 119
    p16 = write(tmp_path / "deep.pgm", b"P5 3 1 65535\n" + np.array([0, 40000, 65535], ">u2").tobytes())
    assert load_map(p16).occupied.tolist() == [[True, False, False]]


def test_image_colour_modes(tmp_path):
    rgb = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]]], np.uint8)
    p = tmp_path / "c.png"
    Image.fromarray(rgb).save(p)
    # luminance: red 76, green 150, blue 29, white 255
    assert load_map(p).occupied.tolist() == [[True, False, True, False]]
    rgba = np.dstack([rgb, np.full((1, 4), 7, np.uint8)])
    Image.fromarray(rgba).save(p)
    assert load_map(p).occupied.tolist() == [[True, False, True, False]]   # alpha ignored
    Image.fromarray(np.array([[0, 255]], np.uint8)).convert("1").save(p)
    assert load_map(p).occupied.tolist() == [[True, False]]
    Image.fromarray(np.array([[0, 255]], np.uint8)).convert("P").save(p)
    assert load_map(p).occupied.tolist() == [[True, False]]
    Image.fromarray(np.array([[0, 65535]], np.uint16)).save(p)
    assert load_map(p).occupied.tolist() == [[True, False]]


@pytest.mark.parametrize("suffix", [".png", ".pgm"])
def test_image_round_trip(tmp_path, suffix):
    g = sn.Grid(np.array([[1, 0, 0], [0, 1, 1]], bool))
    p = save_map(g, tmp_path / f"out{suffix}")
    with Image.open(p) as im:
        assert im.mode == "L" and np.asarray(im).tolist() == [[0, 255, 255], [255, 0, 0]]
    assert load_map(p) == g


def test_image_write_virtual(tmp_path, coded):
    with pytest.raises(MapFormatError) as e:
        save_map(coded, tmp_path / "v.png")
    assert_error(e, tmp_path / "v.png", None, "virtual")
    back = load_map(save_map(coded, tmp_path / "v.png", virtual="free"))
    assert back.occupied.tolist() == coded.occupied.tolist()
    back = load_map(save_map(coded, tmp_path / "v.pgm", virtual="occupied"))
    assert back.occupied.tolist() == coded.blocked.tolist()


@pytest.mark.parametrize(("name", "content", "words"), [
    ("e.png", b"", ["PNG"]),
    ("t.png", b"hello, this is text", ["PNG"]),
    ("j.png", png_bytes([[0, 255]], "PPM"), ["PNG"]),          # a PGM named .png
    ("p.pgm", png_bytes([[0, 255]], "PNG"), ["PPM"]),          # a PNG named .pgm
    ("cut.png", png_bytes(np.arange(400).reshape(20, 20) % 256)[:-30], []),
    ("cut2.png", png_bytes(np.arange(400).reshape(20, 20) % 256)[:45], []),
    ("cut.pgm", b"P5 4 4 255\n" + bytes(5), ["truncated"]),
    ("hdr.pgm", b"P5 4\n", []),
    ("neg.pgm", b"P5 -4 4 255\n" + bytes(16), []),
    ("zero.pgm", b"P5 0 4 255\n", []),
    ("max.pgm", b"P5 2 2 0\n" + bytes(4), []),
    ("plain.pgm", b"P2 2 2 255\n0 1 2\n", []),
    ("bomb.pgm", b"P5 100000 100000 255\n" + bytes(10), []),
])
def test_image_corrupt(tmp_path, name, content, words):
    p = write(tmp_path / name, content)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, *words)


def test_image_huge_size_refused_before_decoding(tmp_path, monkeypatch):
    # under Pillow's bomb limit but over what check_size allows on a machine with 1 MB
    monkeypatch.setattr(sn.maps.grid, "_available_memory", lambda: 1 << 20)
    p = write(tmp_path / "big.pgm", b"P5 4000 4000 255\n" + bytes(100))
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, "would need")


def test_image_bad_threshold(tmp_path):
    p = write(tmp_path / "m.png", png_bytes([[0]]))
    for bad in (-1, 300, float("nan")):
        with pytest.raises(InvalidOptionError):
            load_map(p, threshold=bad)
    with pytest.raises(TypeError):
        load_map(p, threshold=None)


# ---------------------------------------------------------------- codes text

def test_codes_tiny_with_comments_and_commas(tmp_path):
    text = ("# a hand-made map\n"
            "# resolution: 0.25\n"
            "\n"
            "-1, 0, 1   # inline comment\n"
            "  0  2 ,-2\n"
            "\n")
    g = load_map(write(tmp_path / "m.txt", text))
    assert g.codes().tolist() == [[-1, 0, 1], [0, 2, -2]]
    assert g.start == (0, 0) and g.goal == (1, 2) and g.resolution == 0.25
    assert g.virtual.tolist() == [[False, False, False], [False, True, False]]
    assert g.name == "m.txt" and g.origin == (0.0, 0.0, 0.0)


def test_codes_origin_header(tmp_path):
    g = load_map(write(tmp_path / "m.codes", "# origin: [1.5, -2, 0.5]\n0 1\n"))
    assert g.origin == (1.5, -2.0, 0.5)
    g = load_map(write(tmp_path / "m.codes", "# Origin: 1 2\n0 1\n"))
    assert g.origin == (1.0, 2.0, 0.0)


@pytest.mark.parametrize("suffix", [".txt", ".csv", ".codes"])
def test_codes_round_trip(tmp_path, coded, suffix):
    p = save_map(coded, tmp_path / f"m{suffix}")
    back = load_map(p)
    assert back == coded
    assert back.codes().tolist() == coded.codes().tolist()
    assert back.start == (0, 0) and back.goal == (2, 3) and int(back.virtual.sum()) == 2
    assert back.resolution == 0.05 and back.origin == (-1.5, 2.0, 0.0)
    body = [ln for ln in p.read_text().splitlines() if not ln.startswith("#")]
    assert ("," in body[0]) == (suffix == ".csv")


def test_codes_round_trip_awkward_floats(tmp_path):
    g = sn.Grid([[0, 1]], resolution=0.1 + 0.2, origin=(1e-300, -2.5e20, 3.141592653589793))
    back = load_map(save_map(g, tmp_path / "f.txt"))
    assert back.resolution == g.resolution and back.origin == g.origin


CODES_ERRORS = [
    ("0 1 0\n0 1\n", 2, ["got 2 values", "expected 3"]),
    ("0 1\n0 1\n0 1 1 1\n", 3, ["got 4 values", "expected 2"]),
    ("0 1 0\n0 x 0\n", 2, ["'x'", "column 3", "non-integer"]),
    ("0 1 0\n0 0.0 0\n", 2, ["'0.0'", "column 3"]),
    ("# c\n0,1,0\n0,1,1e0\n", 3, ["'1e0'", "column 5"]),
    ("0 3\n", 1, ["'3'", "column 3", "unknown code"]),
    ("0 -3\n", 1, ["'-3'"]),
    ("0 " + "9" * 5000 + "\n", 1, ["unknown code"]),
    ("# resolution: fast\n0 1\n", 1, ["resolution"]),
    ("# resolution: -1\n0 1\n", 1, ["resolution"]),
    ("0 1\n# origin: 1\n", 2, ["origin"]),
]


@pytest.mark.parametrize(("text", "line", "words"), CODES_ERRORS)
def test_codes_errors(tmp_path, text, line, words):
    p = write(tmp_path / "bad.txt", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, line, *words)


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n", "  \n# x\n"])
def test_codes_empty(tmp_path, text):
    p = write(tmp_path / "empty.csv", text)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, "empty")


def test_codes_two_starts(tmp_path):
    p = write(tmp_path / "two.txt", "-1 0\n0 -1\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, "start")


def test_codes_not_utf8(tmp_path):
    p = write(tmp_path / "bin.txt", b"0 1\n\xff\xfe\n")
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, 2, "UTF-8")


# ---------------------------------------------------------------- npy

def test_npy_codes_and_bools(tmp_path):
    p = tmp_path / "m.npy"
    np.save(p, np.array([[-1, 0, 1], [2, 0, -2]], dtype=np.int64))
    g = load_map(p)
    assert g.codes().tolist() == [[-1, 0, 1], [2, 0, -2]] and g.name == "m.npy"
    np.save(p, np.array([[True, False], [False, True]]))
    assert load_map(p).occupied.tolist() == [[True, False], [False, True]]
    np.save(p, np.asfortranarray(np.array([[0, 1, 1], [0, 0, 1]], dtype=">u2")))
    assert load_map(p).occupied.astype(int).tolist() == [[0, 1, 1], [0, 0, 1]]


def test_npy_round_trip(tmp_path, coded):
    p = save_map(coded, tmp_path / "m.npy")
    back = load_map(p)
    assert back.codes().tolist() == coded.codes().tolist()
    assert back.start == coded.start and back.goal == coded.goal
    assert np.array_equal(back.virtual, coded.virtual)
    assert back == coded.replace(resolution=1.0, origin=(0.0, 0.0, 0.0))  # npy keeps no resolution
    assert load_map(p, resolution=0.05).resolution == 0.05


def npy_bytes(array, **kw):
    buf = io.BytesIO()
    np.save(buf, array, **kw)
    return buf.getvalue()


def npz_bytes():
    buf = io.BytesIO()
    np.savez(buf, a=np.zeros((2, 2), np.int8))
    return buf.getvalue()


NPY_HEADER = b"\x93NUMPY\x01\x00"


def raw_npy(header):
    header = header + b" " * (-(len(header) + 11) % 64) + b"\n"
    return NPY_HEADER + len(header).to_bytes(2, "little") + header


@pytest.mark.parametrize(("content", "words"), [
    (b"", ["not a readable .npy"]),
    (b"just text", ["not a readable .npy"]),
    (npy_bytes(np.zeros((2, 2, 2), np.int8)), ["2-D", "(2, 2, 2)"]),
    (npy_bytes(np.zeros(3, np.int8)), ["2-D"]),
    (npy_bytes(np.zeros((2, 2), np.float64)), ["integer or boolean", "float64"]),
    (npy_bytes(np.array([[None, 1]], dtype=object), allow_pickle=True), ["dtype object"]),
    (npy_bytes(np.zeros((2, 2), dtype=[("a", "i1")])), ["integer or boolean"]),
    (npy_bytes(np.array([[0, 5]], np.int8)), ["code 5"]),
    (npy_bytes(np.array([[-1, -1]], np.int8)), ["start"]),
    (npy_bytes(np.zeros((0, 3), np.int8)), ["empty"]),
    (npy_bytes(np.zeros((30, 30), np.int8))[:-10], ["truncated"]),
    (npy_bytes(np.zeros((3, 3), np.int8))[:20], ["not a readable .npy"]),
    (npz_bytes(), ["not a readable .npy"]),
    (raw_npy(b"{'descr': '|i1', 'fortran_order': False, 'shape': (1000000, 1000000), }"),
     ["1,000,000 x 1,000,000", "ceiling", "max_cells="]),
    (raw_npy(b"{'descr': '|i1', 'fortran_order': False, 'shape': (-2, 2), }"), []),
    (raw_npy(b"{'descr': '|i1', 'fortran_order': False, 'shape': (2, 2) "), []),
    (raw_npy(b"{'descr': 'zz', 'fortran_order': False, 'shape': (2, 2), }"), []),
    (b"\x93NUMPY\x09\x00" + bytes(60), ["version"]),
])
def test_npy_errors(tmp_path, content, words):
    p = write(tmp_path / "bad.npy", content)
    with pytest.raises(MapFormatError) as e:
        load_map(p)
    assert_error(e, p, None, *words)


def test_npy_pickle_never_loaded(tmp_path):
    p = write(tmp_path / "pickle.npy", npy_bytes(np.array([[{"x": 1}]], dtype=object),
                                                 allow_pickle=True))
    with pytest.raises(MapFormatError):
        load_map(p)


# ---------------------------------------------------------------- real Moving AI files

# map -> (width, height, '.', blocked, scen rows, last bucket)
REAL = {
    "dao/arena2.map": (281, 209, 24311, 31147 + 3271, 910, 90),
    "maze/maze512-1-0.map": (512, 512, 131071, 131073, 12120, 1211),
    "random/random512-10-0.map": (512, 512, 235900, 26214 + 30, 1780, 177),
    "room/8room_000.map": (512, 512, 206642, 54913 + 589, 2140, 213),
    "street/Berlin_0_512.map": (512, 512, 196667, 65477, 1870, 186),
}


@pytest.fixture(scope="module")
def movingai():
    return movingai_or_skip()


@pytest.mark.parametrize("name", sorted(REAL))
def test_real_maps_and_scenarios(movingai, name):
    width, height, free, blocked, rows, last_bucket = REAL[name]
    g = load_map(movingai / name)
    assert g.shape == (height, width) and g.name == Path(name).name
    assert int(g.free.sum()) == free and int(g.occupied.sum()) == blocked
    raw = (movingai / name).read_bytes()
    assert raw.count(b".") == free
    scen = load_scenarios(movingai / (name + ".scen"))
    assert len(scen) == rows
    assert scen[0].bucket == 0 and scen[-1].bucket == last_bucket
    assert all(s.map == Path(name).name and (s.width, s.height) == (width, height) for s in scen)
    starts = np.array([s.start for s in scen])
    goals = np.array([s.goal for s in scen])
    assert not g.occupied[starts[:, 0], starts[:, 1]].any()
    assert not g.occupied[goals[:, 0], goals[:, 1]].any()


def test_real_scenario_total_and_spot_rows(movingai):
    total = sum(len(load_scenarios(movingai / (n + ".scen"))) for n in REAL)
    assert total == 18820
    arena = load_scenarios(movingai / "dao/arena2.map.scen")
    assert arena[0] == Scenario(0, "arena2.map", 281, 209, (159, 99), (162, 101), 3.82842712)
    assert Scenario(83, "arena2.map", 281, 209, (49, 275), (97, 23), 332.95331879) in arena
    assert Scenario(80, "arena2.map", 281, 209, (5, 92), (201, 278), 321.119841) in arena
    rnd = load_scenarios(movingai / "random/random512-10-0.map.scen")
    assert any(s.start == s.goal and s.optimal_length == 0 for s in rnd if s.bucket == 0)


def test_real_berlin_crlf_without_final_newline(movingai, tmp_path):
    p = movingai / "street/Berlin_0_512.map"
    raw = p.read_bytes()
    assert b"\r\n" in raw and not raw.endswith(b"\n")
    g = load_map(p)
    assert g.shape == (512, 512)
    lf = load_map(write(tmp_path / p.name, raw.replace(b"\r\n", b"\n") + b"\n"))
    assert lf == g


def test_real_round_trip_through_every_format(movingai, tmp_path):
    g = load_map(movingai / "dao/arena2.map")
    for suffix in (".map", ".png", ".pgm", ".npy", ".txt", ".csv"):
        back = load_map(save_map(g, tmp_path / f"arena{suffix}"))
        assert np.array_equal(back.occupied, g.occupied), suffix
    back = load_map(save_map(g.replace(resolution=0.05, origin=(-1.5, 2.0, 0.0)),
                             tmp_path / "arena.yaml"))
    assert np.array_equal(back.occupied, g.occupied)
    assert back.resolution == 0.05 and back.origin == (-1.5, 2.0, 0.0)


# ---------------------------------------------------------------- fuzzing

# SAFENAV_FUZZ_EXAMPLES=5000 runs a longer fuzz locally.
FUZZ = settings(max_examples=int(os.environ.get("SAFENAV_FUZZ_EXAMPLES", 150)), deadline=2000,
                database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


SEEDS = {
    ".map": TINY_MAP.encode(),
    ".scen": SCEN.encode(),
    ".yaml": ROS_YAML.format(image="seed.pgm", negate=0).encode(),
    ".png": png_bytes(np.array([[0, 255, 128], [30, 200, 0]])),
    ".pgm": png_bytes(np.array([[0, 255, 128], [30, 200, 0]]), "PPM"),
    ".txt": b"# resolution: 0.5\n# origin: 1, 2, 0\n-1 0 1\n0 2 -2\n",
    ".csv": b"-1,0,1\n0,2,-2\n",
    ".npy": npy_bytes(np.array([[-1, 0, 1], [0, 2, -2]], np.int8)),
}


@st.composite
def mutated(draw, seed):
    """``seed`` truncated, with bytes flipped, with lines inserted, or with huge numbers."""
    data = bytearray(seed)
    op = draw(st.sampled_from(["truncate", "flip", "insert", "huge", "delete", "mixed"]))
    if op in ("truncate", "mixed"):
        data = data[: draw(st.integers(0, len(data)))]
    if op in ("flip", "mixed") and data:
        for _ in range(draw(st.integers(1, 6))):
            data[draw(st.integers(0, len(data) - 1))] = draw(st.integers(0, 255))
    if op in ("insert", "mixed"):
        lines = bytes(data).split(b"\n")
        at = draw(st.integers(0, len(lines)))
        extra = draw(st.one_of(st.binary(max_size=40),
                               st.sampled_from([b"", b"@@@", b"0 1 2", b"version 1", b"map",
                                                b"height 5", b"mode: raw", b"image: seed.pgm",
                                                b"- 1", b"key: [1, 2", b"!!python/object:x {}"])))
        lines.insert(at, extra)
        data = bytearray(b"\n".join(lines))
    if op == "huge":
        digits = [i for i, b in enumerate(data) if chr(b).isdigit()]
        if digits:
            i = draw(st.sampled_from(digits))
            big = draw(st.sampled_from([b"999999999", b"1000000000000", b"9" * 30,
                                        b"-5", b"00000003"]))
            data[i:i + 1] = big
    if op == "delete" and data:
        i = draw(st.integers(0, len(data) - 1))
        del data[i:i + draw(st.integers(1, 20))]
    return bytes(data)


def any_input(suffix):
    return st.one_of(st.binary(max_size=600), mutated(SEEDS[suffix]))


@pytest.fixture(scope="module")
def fuzzdir(tmp_path_factory):
    d = tmp_path_factory.mktemp("fuzz")
    write(d / "seed.pgm", SEEDS[".pgm"])
    return d


def check_loads_or_map_format_error(path, load=load_map):
    try:
        out = load(path)
    except MapFormatError as exc:
        message = str(exc)
    else:
        assert isinstance(out, (sn.Grid, list))
        return out
    assert str(path) in message
    return None


def test_fuzz_seeds_are_valid(fuzzdir):
    for suffix, seed in SEEDS.items():
        p = write(fuzzdir / f"seed-check{suffix}", seed)
        assert check_loads_or_map_format_error(p, load_scenarios if suffix == ".scen" else load_map)


@pytest.mark.parametrize("suffix", [".map", ".txt", ".csv", ".npy", ".png", ".pgm", ".yaml"])
@pytest.mark.filterwarnings("ignore::PIL.Image.DecompressionBombWarning")
def test_fuzz_loaders(fuzzdir, suffix):
    @FUZZ
    @given(data=any_input(suffix))
    def run(data):
        check_loads_or_map_format_error(write(fuzzdir / f"fuzz{suffix}", data))
    run()


@FUZZ
@given(data=any_input(".scen"))
def test_fuzz_scenarios(fuzzdir, data):
    out = check_loads_or_map_format_error(write(fuzzdir / "fuzz.scen", data), load_scenarios)
    assert out is None or all(isinstance(s, Scenario) for s in out)


@FUZZ
@given(data=any_input(".pgm"))
@pytest.mark.filterwarnings("ignore::PIL.Image.DecompressionBombWarning")
def test_fuzz_ros_image(fuzzdir, data):
    """A valid YAML naming a corrupted image."""
    write(fuzzdir / "img.pgm", data)
    p = write(fuzzdir / "img.yaml", ROS_YAML.format(image="img.pgm", negate=0))
    check_loads_or_map_format_error(p)


@FUZZ
@given(h=st.integers(1, 10**30), w=st.integers(1, 10**30),
       suffix=st.sampled_from([".map", ".pgm", ".npy"]))
@pytest.mark.filterwarnings("ignore::PIL.Image.DecompressionBombWarning")
def test_fuzz_huge_headers(fuzzdir, h, w, suffix):
    if suffix == ".map":
        data = f"type octile\nheight {h}\nwidth {w}\nmap\n...\n".encode()
    elif suffix == ".pgm":
        data = f"P5 {w} {h} 255\n".encode() + bytes(64)
    else:
        data = raw_npy(f"{{'descr': '|i1', 'fortran_order': False, 'shape': ({h}, {w}), }}".encode())
    p = write(fuzzdir / f"huge{suffix}", data + bytes(16))
    out = check_loads_or_map_format_error(p)
    assert out is None or out.shape[0] * out.shape[1] <= 16 + 64 + 5


# ------------------------------------------------------- fidelity to map_server / map_saver
def test_ros_round_trip_keeps_unknown_cells(tmp_path):
    """A ROS map with unknown (205) cells, saved and read back: the same grid, the same unknown cells."""
    rng = np.random.default_rng(19)
    pixels = rng.choice(np.array([0, 205, 254], np.uint8), size=(30, 40), p=[0.2, 0.3, 0.5])
    write(tmp_path / "m.pgm", png_bytes(pixels.tolist(), "PPM"))
    p = write(tmp_path / "m.yaml", ROS_YAML.format(image="m.pgm", negate=0))
    for unknown in ("occupied", "free"):
        g = load_map(p, unknown=unknown)
        assert (g.occupancy == -1).sum() == (pixels == 205).sum() > 0
        again = load_map(save_map(g, tmp_path / f"again_{unknown}.yaml") or tmp_path / f"again_{unknown}.yaml",
                         unknown=unknown)
        assert again == g and np.array_equal(again.occupancy, g.occupancy)
        saved = np.asarray(Image.open(tmp_path / f"again_{unknown}.pgm"))
        assert np.array_equal(saved == 205, pixels == 205)       # map_saver's value for unknown


@pytest.mark.parametrize("suffix", [".jpg", ".bmp", ".tif", ".gif", ".webp"])
def test_any_pillow_image_is_a_map(tmp_path, suffix):
    pixels = np.full((12, 16), 255, np.uint8)
    pixels[3:9, 5:7] = 0
    path = tmp_path / f"m{suffix}"
    Image.fromarray(pixels).save(path, quality=95) if suffix == ".jpg" else Image.fromarray(pixels).save(path)
    g = load_map(path)
    assert np.array_equal(g.occupied, pixels < 128)


def test_lossy_images_are_not_written(tmp_path):
    g = sn.Grid([[0, 1]])
    with pytest.raises(MapFormatError, match="lossy"):
        save_map(g, tmp_path / "m.jpg")
    save_map(g, tmp_path / "m.bmp")
    assert load_map(tmp_path / "m.bmp") == g


def test_ros_yaml_may_name_a_jpeg_image(tmp_path):
    pixels = np.full((8, 8), 254, np.uint8)
    pixels[2:6, 3] = 0
    Image.fromarray(pixels).save(tmp_path / "m.jpg", quality=100)
    p = write(tmp_path / "m.yaml", ROS_YAML.format(image="m.jpg", negate=0))
    assert np.array_equal(load_map(p).occupied, pixels < 100)
