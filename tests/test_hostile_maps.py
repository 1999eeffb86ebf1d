"""Hostile and unusual map files (issue 14): every one refused or read quickly, in bounded memory,
with a MapFormatError naming the file, the key and the line; ROS maps read as map_server reads them.

Every hostile file is built here, small, at run time.
"""

import io
import math
import os
import struct
import subprocess
import sys
import time
import zlib

import numpy as np
import pytest
from PIL import Image

import safenav as sn
from safenav.errors import InvalidOptionError, MapFormatError
from safenav.maps.formats import MAX_CELLS, SUFFIXES, load_map
from safenav.maps.formats.image import image_samples, luminance
from safenav.maps.formats.ros import map_server_occupancy

ROS_YAML = ("image: {image}\nresolution: {resolution}\norigin: {origin}\nnegate: {negate}\n"
            "occupied_thresh: {occ}\nfree_thresh: {free}\n")
LINES = {"image": 1, "resolution": 2, "origin": 3, "negate": 4, "occupied_thresh": 5,
         "free_thresh": 6, "mode": 7}


def ros_yaml(tmp_path, name="m.yaml", *, mode=None, **values):
    fields = dict(image="m.pgm", resolution="0.05", origin="[-1.5, 2.0, 0.0]", negate="0",
                  occ="0.65", free="0.196")
    fields.update(values)
    text = ROS_YAML.format(**fields) + (f"mode: {mode}\n" if mode is not None else "")
    p = tmp_path / name
    p.write_text(text)
    return p


def pgm(tmp_path, pixels, name="m.pgm"):
    p = tmp_path / name
    Image.fromarray(np.asarray(pixels, np.uint8)).save(p, format="PPM")
    return p


def png16(array, color_type):
    """A 16-bit PNG (colour type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA), written by hand."""
    a = np.asarray(array, dtype=np.uint16)
    h, w = a.shape[:2]
    rows = b"".join(b"\x00" + a[r].astype(">u2").tobytes() for r in range(h))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, color_type, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def declared_png(width, height):
    """A small 8-bit grey PNG whose header declares ``width`` x ``height`` (data: one short row)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00" * 1000)) + chunk(b"IEND", b""))


def refused(path, *words, line=None, seconds=5.0, key=None, **opts):
    """Load ``path``; assert a MapFormatError naming the file (and key/line/words), quickly."""
    t0 = time.perf_counter()
    with pytest.raises(MapFormatError) as e:
        load_map(path, **opts)
    elapsed = time.perf_counter() - t0
    exc = e.value
    msg = str(exc)
    assert elapsed < seconds, f"{elapsed:.2f} s: {msg}"
    assert exc.path == str(path) and str(path) in msg
    assert len(msg) < 1000, f"message of {len(msg)} characters"
    assert "object at 0x" not in msg
    if key is not None:
        assert repr(key) in msg, msg
    if line is not None:
        assert exc.line == line and f"line {line}" in msg, msg
    for w in words:
        assert w in msg, msg
    return exc


# ---------------------------------------------------------------- not regular files


@pytest.mark.timeout(20)
@pytest.mark.parametrize("suffix", SUFFIXES)
def test_fifo_with_any_map_suffix_is_refused_without_hanging(tmp_path, suffix):
    fifo = tmp_path / f"pipe{suffix}"
    os.mkfifo(fifo)
    refused(fifo, "FIFO", "regular file")


@pytest.mark.timeout(20)
def test_yaml_pointing_at_a_fifo(tmp_path):
    os.mkfifo(tmp_path / "m.pgm")
    y = ros_yaml(tmp_path)
    refused(y, "FIFO", str(tmp_path / "m.pgm"), key="image", line=1)


@pytest.mark.timeout(20)
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_devices_are_refused_directly_and_through_yaml(tmp_path, device):
    if not os.path.exists(device):
        pytest.skip(f"{device} does not exist on this system")
    y = ros_yaml(tmp_path, image=device)
    refused(y, "character device", device, key="image", line=1)
    link = tmp_path / "zero.pgm"
    link.symlink_to(device)
    refused(link, "character device")
    y2 = ros_yaml(tmp_path, "l.yaml", image="zero.pgm")
    refused(y2, "character device", key="image", line=1)


@pytest.mark.timeout(20)
def test_directory_named_like_an_image(tmp_path):
    (tmp_path / "m.pgm").mkdir()
    refused(ros_yaml(tmp_path), "directory", key="image", line=1)


@pytest.mark.timeout(20)
def test_huge_sparse_file_is_refused_from_its_size(tmp_path):
    p = tmp_path / "huge.pgm"
    with open(p, "wb") as f:
        f.truncate(10**10)  # sparse: no disk used
    refused(p, "10,000,000,000 bytes", "max_cells=")
    y = tmp_path / "big.yaml"
    with open(y, "wb") as f:
        f.truncate(5 << 20)
    refused(y, "bytes")


@pytest.mark.timeout(20)
def test_file_objects_are_a_type_error_naming_the_type():
    for obj in (io.BytesIO(b"type octile\n"), io.StringIO("x"), 42):
        with pytest.raises(TypeError) as e:
            load_map(obj)
        assert type(obj).__name__ in str(e.value) and "0x" not in str(e.value)


@pytest.mark.timeout(20)
def test_nul_bytes(tmp_path):
    with pytest.raises(MapFormatError, match="NUL"):
        load_map("m\x00.pgm")
    pgm(tmp_path, [[0]])
    y = ros_yaml(tmp_path, image='"m\\0.pgm"')
    refused(y, "NUL", key="image", line=1)


# ---------------------------------------------------------------- YAML


def bomb(levels=9, width=9):
    lines = ["a0: &a0 [lol]"]
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return "\n".join(lines) + "\n", f"*a{levels}"


@pytest.mark.timeout(20)
@pytest.mark.parametrize("key", ["image", "resolution", "origin", "negate", "occupied_thresh",
                                 "free_thresh", "mode"])
def test_billion_laughs_in_every_key(tmp_path, key):
    head, alias = bomb()
    pgm(tmp_path, [[0]])
    fields = {"image": "image", "resolution": "resolution", "origin": "origin", "negate": "negate",
              "occupied_thresh": "occ", "free_thresh": "free"}
    y = ros_yaml(tmp_path, **({fields[key]: alias} if key != "mode" else {}),
                 mode=alias if key == "mode" else None)
    y.write_text(head + y.read_text())
    exc = refused(y, "a list of 9 items", key=key, line=LINES[key] + 10)
    assert exc.line == LINES[key] + 10


@pytest.mark.timeout(20)
@pytest.mark.parametrize(("key", "field"), [("resolution", "resolution"), ("occupied_thresh", "occ"),
                                       ("free_thresh", "free"), ("negate", "negate")])
@pytest.mark.parametrize("digits", [400, 5000])
def test_huge_integers_are_map_format_errors(tmp_path, key, field, digits):
    pgm(tmp_path, [[0]])
    y = ros_yaml(tmp_path, **{field: "9" * digits})
    exc = refused(y)
    if digits == 400:  # a 5000-digit integer is refused by the YAML parser itself
        assert exc.line == LINES[key] and repr(key) in str(exc)
        assert "400 digits" in str(exc)


@pytest.mark.timeout(20)
def test_huge_integer_in_origin(tmp_path):
    pgm(tmp_path, [[0]])
    y = ros_yaml(tmp_path, origin=f"[{'1' * 400}, 0, 0]")
    refused(y, "list of 3 items", key="origin", line=3)


@pytest.mark.timeout(20)
def test_deep_nesting_and_tags_are_refused(tmp_path):
    pgm(tmp_path, [[0]])
    y = tmp_path / "deep.yaml"
    y.write_text("image: " + "[" * 100_000 + "]" * 100_000 + "\n")
    refused(y)
    y.write_text("image: !!python/name:os.system\n")
    refused(y, "YAML")


@pytest.mark.timeout(20)
@pytest.mark.parametrize("resolution", ["1.0e-320", "1e-10", "2e9", ".inf", "-0.05", "0"])
def test_resolution_outside_the_range(tmp_path, resolution):
    pgm(tmp_path, [[0]])
    refused(ros_yaml(tmp_path, resolution=resolution), key="resolution", line=2)


def test_codes_header_resolution_outside_the_range(tmp_path):
    p = tmp_path / "m.txt"
    p.write_text("# a map\n# resolution: 1e-320\n0 1\n")
    refused(p, "resolution", line=2)


# ---------------------------------------------------------------- numeric strings (map_server's yaml-cpp)


@pytest.mark.timeout(20)
@pytest.mark.parametrize(("text", "value"), [('"0.05"', 0.05), ("5e-2", 0.05), ("'5E-2'", 0.05),
                                        ("0.05", 0.05), ('"+0.5"', 0.5), ("'1'", 1.0), ('".5"', 0.5),
                                        ('"0.05 "', 0.05)])
def test_numeric_strings_are_numbers(tmp_path, text, value):
    pgm(tmp_path, [[0, 254]])
    g = load_map(ros_yaml(tmp_path, resolution=text, origin=f'["{value}", "-2.5e1", 0]',
                          occ='"0.65"', free="19.6e-2", negate='"1"'))
    assert g.resolution == value and g.origin == (value, -25.0, 0.0)
    assert g.occupied.tolist() == [[False, True]]  # negate: "1"


@pytest.mark.timeout(20)
@pytest.mark.parametrize("text", ['"0x10"', '"1_000"', '"inf"', '"nan"', '"0.05m"', '" 0.05"',
                                  '"five"', "true", "[0.05]", "{a: 1}", "null"])
def test_non_numeric_strings_are_refused(tmp_path, text):
    pgm(tmp_path, [[0]])
    refused(ros_yaml(tmp_path, resolution=text), key="resolution", line=2)


@pytest.mark.timeout(20)
@pytest.mark.parametrize(("text", "negate"), [("0", False), ("1", True), ("'0'", False), ('"1"', True),
                                         ("2", True), ("-1", True), (" 1 ", True)])
def test_negate_forms(tmp_path, text, negate):
    """map_server reads negate with yaml-cpp's as<int>: any whole number, quoted or not; non-zero negates."""
    pgm(tmp_path, [[0, 254]])
    g = load_map(ros_yaml(tmp_path, negate=text))
    assert g.occupied.tolist() == ([[False, True]] if negate else [[True, False]])


@pytest.mark.timeout(20)
@pytest.mark.parametrize("text", ["true", "false", '"true"', "yes", "'yes'", "0.0", "1.5", "on"])
def test_negate_that_map_server_refuses(tmp_path, text):
    pgm(tmp_path, [[0, 254]])
    with pytest.raises(MapFormatError, match=r"'negate' must be an integer \(0 or 1\), as map_server reads it"):
        load_map(ros_yaml(tmp_path, negate=text))


# ---------------------------------------------------------------- pixel ceiling


@pytest.mark.timeout(20)
def test_png_declaring_ten_thousand_squared_is_refused_before_decoding(tmp_path):
    data = declared_png(10_000, 10_000)
    assert len(data) < 2000
    p = tmp_path / "bomb.png"
    p.write_bytes(data)
    refused(p, "10,000 x 10,000", f"ceiling of {MAX_CELLS:,} cells", "max_cells=", seconds=2)
    (tmp_path / "m.png").write_bytes(data)
    refused(ros_yaml(tmp_path, image="m.png"), "ceiling", key="image", line=1, seconds=2)
    big = tmp_path / "pillow.png"
    big.write_bytes(declared_png(30_000, 30_000))  # beyond Pillow's own bomb limit too
    refused(big, "pixels", seconds=2)


@pytest.mark.timeout(20)
def test_ceiling_is_configurable(tmp_path):
    p = pgm(tmp_path, np.zeros((4, 4)), name="s.pgm")
    exc = refused(p, "4 x 4 = 16 cells", "ceiling of 10 cells", max_cells=10)
    assert "max_cells=16" in str(exc)
    assert load_map(p, max_cells=16).shape == (4, 4)
    for suffix, content in ((".map", "type octile\nheight 4\nwidth 4\nmap\n" + "....\n" * 4),
                            (".txt", "0 0 0 0\n" * 4)):
        q = tmp_path / f"s{suffix}"
        q.write_text(content)
        refused(q, "ceiling of 10 cells", max_cells=10)
        assert load_map(q, max_cells=16).shape == (4, 4)
    with pytest.raises(InvalidOptionError):
        load_map(p, max_cells=0)
    with pytest.raises(TypeError):
        load_map(p, max_cells=1.5)


@pytest.mark.timeout(60)
def test_hostile_files_stay_under_a_gigabyte(tmp_path):
    """All the hostile inputs above, in a fresh process whose peak memory is measured."""
    for name, data in (("bomb.png", declared_png(10_000, 10_000)),
                       ("wide.png", declared_png(7000, 7000))):
        (tmp_path / name).write_bytes(data)
    head, alias = bomb()
    (tmp_path / "bomb.yaml").write_text(head + ROS_YAML.format(
        image=alias, resolution="0.05", origin="[0, 0, 0]", negate=0, occ=0.65, free=0.196))
    (tmp_path / "zero.yaml").write_text(ROS_YAML.format(
        image="/dev/zero", resolution="0.05", origin="[0, 0, 0]", negate=0, occ=0.65, free=0.196))
    (tmp_path / "img.yaml").write_text(ROS_YAML.format(
        image="bomb.png", resolution="0.05", origin="[0, 0, 0]", negate=0, occ=0.65, free=0.196))
    code = f"""
import resource, sys, time
from pathlib import Path
import safenav as sn
d = Path({str(tmp_path)!r})
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.perf_counter()
for name in ("bomb.png", "wide.png", "bomb.yaml", "zero.yaml", "img.yaml"):
    try:
        sn.load_map(d / name)
    except sn.MapFormatError:
        pass
    else:
        sys.exit(name + " loaded")
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - base, time.perf_counter() - t0)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr + out.stdout
    grown_kib, seconds = out.stdout.split()
    assert int(grown_kib) < 1 << 20, f"peak memory grew by {int(grown_kib) / 1024:.0f} MiB"
    assert float(seconds) < 5


# ---------------------------------------------------------------- 16-bit and colour modes


def _expected_samples(a16):
    return (np.asarray(a16, np.uint32) >> 8).astype(np.uint8)


@pytest.mark.parametrize(("color_type", "bands"), [(0, "L"), (2, "RGB"), (4, "LA"), (6, "RGBA")])
def test_sixteen_bit_samples_keep_their_high_byte_in_every_mode(tmp_path, color_type, bands):
    rng = np.random.default_rng(14)
    channels = len(bands)
    a16 = rng.integers(0, 65536, size=(6, 7, channels), dtype=np.uint32)
    a16[0, :, :] = [[0x7FFF], [0x8000], [0x80FF], [0xFFFF], [0x0000], [0x00FF], [0xFF00]]
    if bands == "LA":
        a16[..., 0] = a16[..., 0]
    arr = a16[..., 0] if channels == 1 else a16
    p = tmp_path / "deep.png"
    p.write_bytes(png16(arr, color_type))
    with Image.open(p) as im:
        im.load()
        samples, got_bands = image_samples(p, im)
    want = _expected_samples(arr)
    if bands == "LA" and got_bands == "RGBA":  # Pillow opens 16-bit grey+alpha as RGBA
        want = np.dstack([want[..., 0]] * 3 + [want[..., 1]])
        bands = "RGBA"
    assert got_bands == bands
    assert np.array_equal(samples, want)
    # read_image: luminance of the 8-bit samples, bit-exact with Pillow's convert("L")
    eight = Image.fromarray(want.squeeze() if want.ndim == 3 and want.shape[2] == 1 else want)
    assert np.array_equal(luminance(samples, got_bands), np.asarray(eight.convert("L")))
    g = load_map(p, threshold=128)
    assert np.array_equal(g.occupied, np.asarray(eight.convert("L")) < 128)


def test_sixteen_bit_pgm(tmp_path):
    p = tmp_path / "deep.pgm"
    p.write_bytes(b"P5 4 1 65535\n" + np.array([0x7FFF, 0x8000, 0x80FF, 0xFFFF], ">u2").tobytes())
    assert load_map(p).occupied.tolist() == [[True, False, False, False]]  # 0x7f = 127 < 128


def test_luminance_matches_pillow_on_random_colours():
    rng = np.random.default_rng(1)
    rgb = rng.integers(0, 256, size=(64, 64, 3), dtype=np.uint8)
    assert np.array_equal(luminance(rgb, "RGB"), np.asarray(Image.fromarray(rgb).convert("L")))


def test_palette_and_colour_key_images(tmp_path):
    p = tmp_path / "p.png"
    Image.fromarray(np.array([[0, 255, 100]], np.uint8)).convert("P").save(p)
    assert load_map(p).occupied.tolist() == [[True, False, True]]
    q = tmp_path / "k.png"
    Image.fromarray(np.array([[0, 7, 255]], np.uint8)).save(q, transparency=7)
    with Image.open(q) as im:
        im.load()
        samples, bands = image_samples(q, im)
    assert bands == "LA" and samples[..., 1].tolist() == [[255, 0, 255]]


# ---------------------------------------------------------------- map_server arithmetic


def ros1_cell(pixel, bands, mode, negate, occ_t, free_t):
    """ROS 1 map_server (navigation 1.17 image_loader.cpp) for one pixel, written out scalar by scalar."""
    chans = list(pixel) if bands != "L" else [pixel]
    if bands == "LA":  # SDL_image turns grey+alpha into RGBA
        chans = [chans[0]] * 3 + [chans[1]]
    n_channels = len(chans)
    has_alpha = bands in ("LA", "RGBA")
    avg_channels = n_channels if (mode == "trinary" or not has_alpha) else n_channels - 1
    color_avg = sum(chans[:avg_channels]) / float(avg_channels)
    alpha = 1 if n_channels == 1 else chans[-1]
    if negate:
        color_avg = 255 - color_avg
    if mode == "raw":
        value = int(color_avg)
        return value if value <= 100 else -1
    occ = (255 - color_avg) / 255.0
    if occ > occ_t:
        return 100
    if occ < free_t:
        return 0
    if mode == "trinary" or alpha < 1.0:
        return -1
    ratio = (occ - free_t) / (occ_t - free_t)
    return int(1 + 98 * ratio)


def nav2_cell(pixel, bands, mode, negate, occ_t, free_t):
    """Nav2 map_io.cpp (GraphicsMagick, Q16) for one pixel, written out scalar by scalar."""
    chans = list(pixel) if bands != "L" else [pixel]
    if bands in ("L", "LA"):
        rgb, alpha = [chans[0]] * 3, (chans[1] if bands == "LA" else None)
    else:
        rgb, alpha = chans[:3], (chans[3] if bands == "RGBA" else None)
    quantums = [c * 257 for c in rgb]
    if mode == "trinary" and alpha is not None:
        quantums.append(alpha * 257)
    shade = (sum(float(q) for q in quantums) / len(quantums)) / 65535.0
    occ = shade if negate else 1.0 - shade
    if mode == "trinary":
        return 100 if occ_t < occ else 0 if occ < free_t else -1
    if mode == "scale":
        if alpha is not None and alpha != 255:
            return -1
        if occ_t < occ:
            return 100
        if occ < free_t:
            return 0
        return int(np.rint((occ - free_t) / (occ_t - free_t) * 100.0))
    percent = math.floor(shade * 255 + 0.5)
    return percent if 0 <= percent <= 100 else -1


THRESHOLDS = [(0.65, 0.196), (0.65, 0.2), (0.6, 0.25), (1.0, 0.0), (0.9, 0.1), (0.5, 0.5)]


@pytest.mark.parametrize("mode", ["trinary", "scale", "raw"])
@pytest.mark.parametrize("negate", [False, True])
@pytest.mark.parametrize(("rule", "cell"), [("ros1", ros1_cell), ("nav2", nav2_cell)])
def test_every_grey_level_matches_the_cited_formula(mode, negate, rule, cell):
    grey = np.arange(256, dtype=np.uint8)[None, :]
    for occ_t, free_t in THRESHOLDS:
        if occ_t == free_t and mode == "scale":
            continue  # 0/0 in map_server: undefined
        got = map_server_occupancy(grey, "L", mode=mode, negate=negate, occupied_thresh=occ_t,
                                   free_thresh=free_t, rule=rule)
        want = [cell(int(v), "L", mode, negate, occ_t, free_t) for v in range(256)]
        assert got[0].tolist() == want, (occ_t, free_t)


@pytest.mark.parametrize("bands", ["LA", "RGB", "RGBA"])
@pytest.mark.parametrize("mode", ["trinary", "scale", "raw"])
@pytest.mark.parametrize(("rule", "cell"), [("ros1", ros1_cell), ("nav2", nav2_cell)])
def test_colour_and_alpha_pixels_match_the_cited_formula(bands, mode, rule, cell):
    rng = np.random.default_rng(len(bands) + len(mode))
    pix = rng.integers(0, 256, size=(40, 50, len(bands)), dtype=np.uint8)
    pix[:5, :, -1] = 0       # fully transparent (or blue 0 for RGB)
    pix[5:10, :, -1] = 255   # opaque
    pix[10:15, :, -1] = 1
    for negate in (False, True):
        for occ_t, free_t in THRESHOLDS[:5]:
            got = map_server_occupancy(pix, bands, mode=mode, negate=negate, occupied_thresh=occ_t,
                                       free_thresh=free_t, rule=rule)
            want = [[cell(tuple(int(c) for c in pix[r, c_]), bands, mode, negate, occ_t, free_t)
                     for c_ in range(pix.shape[1])] for r in range(pix.shape[0])]
            assert got.tolist() == want


def test_a_pixel_exactly_on_a_threshold(tmp_path):
    # grey 204: occ = (255 - 204) / 255.0 == 0.2 exactly under ROS 1; 1 - 0.8 = 0.19999999999999996 under Nav2
    assert (255 - 204) / 255.0 == 0.2 and 1.0 - 204 * 257 / 65535.0 < 0.2
    pgm(tmp_path, [[204, 102]])
    y = ros_yaml(tmp_path, free="0.2", occ="0.6")
    ros1, nav2 = load_map(y), load_map(y, rule="nav2")
    assert ros1.occupancy.tolist() == [[-1, -1]]  # 102: occ = 0.6, not above 0.6
    assert nav2.occupancy.tolist() == [[0, -1]]
    assert ros1.occupied.tolist() == [[True, True]] and nav2.occupied.tolist() == [[False, True]]


@pytest.mark.timeout(20)
def test_a_speed_mask_in_scale_mode_is_free_and_graded(tmp_path):
    # like Nav2's depot_speed.yaml: occupied_thresh 1.0, free_thresh 0.0, every grey graded
    levels = np.tile(np.array([255, 200, 150, 100, 50, 1], np.uint8), (4, 1))
    img = tmp_path / "speed.png"
    Image.fromarray(levels).save(img)
    y = ros_yaml(tmp_path, image="speed.png", occ="1.0", free="0.0", mode="scale")
    g = load_map(y)
    assert not g.occupied.any()
    want = [int(1 + 98 * ((255 - v) / 255.0 - 0.0) / (1.0 - 0.0)) for v in levels[0].tolist()]
    assert g.occupancy[0].tolist() == want == [1, 22, 41, 60, 79, 98]
    nav2 = load_map(y, rule="nav2").occupancy[0].tolist()
    assert nav2 == [int(np.rint((1 - v * 257 / 65535.0) * 100)) for v in levels[0].tolist()]
    plan = sn.astar(g, (0, 0), (3, 5), weights=g.occupancy_weights(alpha=2.0))
    assert plan.found
    assert load_map(y, unknown="free") == g


def test_scale_mode_blue_channel_quirk_of_ros1(tmp_path):
    # ROS 1 reads the last channel as alpha: an RGB grey-ish pixel with blue 0, in between, is unknown
    img = tmp_path / "c.png"
    Image.fromarray(np.array([[[200, 100, 0], [100, 100, 100]]], np.uint8)).save(img)
    y = ros_yaml(tmp_path, image="c.png", mode="scale")
    assert load_map(y).occupancy[0, 0] == -1
    assert load_map(y, rule="nav2").occupancy[0, 0] >= 0


def test_bad_rule_and_mode_options(tmp_path):
    pgm(tmp_path, [[0]])
    y = ros_yaml(tmp_path)
    with pytest.raises(InvalidOptionError, match="rule"):
        load_map(y, rule="nav1")
    with pytest.raises(TypeError):
        load_map(y, rule=2)
    with pytest.raises(InvalidOptionError):
        map_server_occupancy(np.zeros((1, 1), np.uint8), "L", mode="fuzzy")
