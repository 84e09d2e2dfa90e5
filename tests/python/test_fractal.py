"""glint.terrain, glint.dimension, glint.curve and glint.color.convert against the CLI."""

import math
import re

import numpy as np
import pytest

import glint


def cli_heightmap(cli, tmp_path, *args):
    path = tmp_path / "h.png"
    cli("terrain", *args, "--heightmap", path)
    return glint.read_png(path)[:, :, 0]


def unorm16(heights):
    low, high = heights.min(), heights.max()
    scaled = np.clip((heights - low) / np.float32(high - low), 0, 1)
    return (scaled * np.float32(65535) + np.float32(0.5)).astype(np.uint16)


@pytest.mark.parametrize("method, size, extra, kwargs", [
    ("fbm", 65, ["--octaves", "5"], {"octaves": 5}),
    ("midpoint", 65, ["--shape", "cone"], {"shape": "cone"}),
    ("diamond-square", 33, [], {}),
    ("spectral", 64, ["--shape", "0,1,0;1,3,1;0,1,0"], {"shape": np.array([[0, 1, 0], [1, 3, 1], [0, 1, 0]])}),
])
def test_terrain_matches_cli_heightmap(cli, tmp_path, method, size, extra, kwargs):
    expected = cli_heightmap(cli, tmp_path, "--method", method, "--size", size, "--seed", 7, "--dimension", 2.3,
                             *extra)
    heights = glint.terrain(method, 2.3, size, 7, threads=2, **kwargs)
    assert heights.dtype == np.float32 and heights.shape == (size, size)
    assert heights.min() == 0 and heights.max() == 1
    assert not heights.flags.owndata
    assert np.array_equal(unorm16(heights), expected)


def test_terrain_errors(cli, tmp_path):
    done = cli("terrain", "--octaves", "-1", "--heightmap", tmp_path / "h.png", check=False)
    with pytest.raises(ValueError) as raised:
        glint.terrain(octaves=-1)
    assert str(raised.value).startswith("octaves: ")
    assert done.stderr.strip() == "glint: --" + str(raised.value)
    with pytest.raises(ValueError, match="method: "):
        glint.terrain("perlin")
    with pytest.raises(ValueError, match="shape: expected"):
        glint.terrain(shape="dome")
    with pytest.raises(ValueError, match="dimension"):
        glint.terrain(dimension=3.5)


def keyword_message(cli_stderr):
    """The CLI's one line with its flags (--shape-height) written as Python's keywords (shape_height)."""
    return re.sub(r"--([a-z-]+)", lambda m: m.group(1).replace("-", "_"), cli_stderr.strip().removeprefix("glint: "))


@pytest.mark.parametrize("args, kwargs", [
    (["--dimension", "3.5"], {"dimension": 3.5}),
    (["--size", "9000"], {"size": 9000}),
    (["--method", "midpoint", "--size", "100"], {"method": "midpoint", "size": 100}),
    (["--amplitude", "0"], {"amplitude": 0}),
    (["--frequency", "0"], {"frequency": 0}),
    (["--lacunarity", "1"], {"lacunarity": 1}),
    (["--octaves", "99"], {"octaves": 99}),
    (["--method", "spectral", "--tile", "1,0"], {"method": "spectral", "tile": (1, 0)}),
    (["--method", "perlin"], {"method": "perlin"}),
    (["--shape", "0,1,0;1,0,1", "--method", "diamond-square", "--size", "257"],
     {"shape": np.array([[0, 1, 0], [1, 0, 1.]]), "method": "diamond-square", "size": 257}),
])
def test_terrain_refuses_what_the_cli_refuses_with_its_message(cli, tmp_path, args, kwargs):
    done = cli("terrain", *args, "--heightmap", tmp_path / "h.png", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        glint.terrain(**kwargs)
    assert str(raised.value) == keyword_message(done.stderr)


def cli_dimension(cli, path, *args):
    out = cli("dimension", path, *args).stdout
    return [float(d) for d in re.findall(r"D = ([0-9.]+)", out)]


def test_dimension_of_heightmap_matches_cli(cli, tmp_path):
    heights = glint.terrain("fbm", 2.2, 129, 3)
    path = tmp_path / "h.png"
    cli("terrain", "--dimension", "2.2", "--size", "129", "--seed", "3", "--heightmap", path)
    expected = cli_dimension(cli, path)
    ours = glint.dimension(glint.read_png(path)[:, :, 0].astype(np.float32))
    assert [round(ours["dimension"], 3), round(ours["cross_check"]["dimension"], 3)] == expected
    assert ours["method"] == "madogram" and ours["cross_check"]["method"] == "power spectrum"
    assert abs(glint.dimension(heights)["dimension"] - 2.2) < 0.15
    assert glint.dimension(heights, method="spectrum")["cross_check"] is None


def test_curve_matches_cli_csv_and_dimension(cli, tmp_path):
    path = tmp_path / "c.csv"
    cli("curve", "koch", "--initiator", "square", "--generator", "square-bump", "--depth", 3, "-o", path)
    expected = np.loadtxt(path, delimiter=",")
    ours = glint.curve("koch", 3, initiator="square", generator="square-bump")
    assert ours.dtype == np.float64 and ours.shape == expected.shape
    assert np.array_equal(ours, expected)
    fit = glint.dimension(ours)
    assert fit["method"] == "box counting"
    assert [round(fit["dimension"], 3)] == cli_dimension(cli, path)[:1]
    assert 1.3 < fit["dimension"] < 1.6  # 1.5 in the limit; depth 3 is coarse
    points = glint.dimension(ours, points=True)
    assert [round(points["dimension"], 3)] == cli_dimension(cli, path, "--points")[:1]


def test_curves_with_several_polylines_are_split_by_nan(cli, tmp_path):
    path = tmp_path / "plant.csv"
    cli("curve", "plant", "--depth", 2, "-o", path)
    rows = [line for line in path.read_text().splitlines()]
    ours = glint.curve("plant", 2)
    breaks = np.isnan(ours[:, 0])
    assert breaks.sum() == rows.count("") > 0
    assert np.array_equal(ours[~breaks], np.loadtxt(path, delimiter=","))


def test_lsystem_and_curve_errors():
    square = glint.curve("lsystem", 2, axiom="F", rules=["F=F+F-F-F+F"], angle=90)
    assert square.shape == (26, 2)
    with pytest.raises(ValueError, match="^curve: unknown curve 'spiral'"):
        glint.curve("spiral")
    with pytest.raises(ValueError, match="^curve: generator: "):
        glint.curve("koch", generator="0,0 1")
    with pytest.raises(ValueError, match="axiom is required"):
        glint.curve("lsystem")
    with pytest.raises(ValueError, match="curve: "):
        glint.curve("hilbert", 40)


def test_dimension_errors():
    with pytest.raises(ValueError, match="^dimension: method: "):
        glint.dimension(np.zeros((8, 8), np.float32), method="box")
    with pytest.raises(ValueError, match="needs a profile"):
        glint.dimension(np.array([[0, 0], [1, 1], [0, 1], [1, 0.]]), method="madogram")
    with pytest.raises(ValueError, match=r"heightmap \(H, W\) or points"):
        glint.dimension(np.zeros(5))


def cli_color(cli, value, space):
    text = cli("color", value, "--to", space).stdout.strip()
    return [float(v) for v in text.split(":", 1)[1].split(",")]


@pytest.mark.parametrize("source, value, target", [
    ("rgb", [0.3, 0.2, 0.4], "cmyk"), ("cmyk", [0.1, 0.2, 0, 0.6], "rgb"), ("rgb", [0.3, 0.2, 0.4], "hsv"),
    ("hsl", [200, 0.5, 0.4], "rgb"), ("rgb", [0.3, 0.2, 0.4], "lab"), ("lab", [50, 10, -20], "xyz"),
    ("rgb", [0.9, 0.5, 0.1], "srgb-linear"), ("hsv", [30, 0.5, 0.5], "cmy")])
def test_color_convert_matches_cli(cli, source, value, target):
    expected = cli_color(cli, source + ":" + ",".join(map(str, value)), target)
    ours = glint.color.convert(np.array(value), source, target)
    assert np.allclose(ours, expected, rtol=0, atol=5e-7)


def test_color_convert_is_vectorised_over_any_shape():
    rng = np.random.default_rng(1)
    rgb = rng.random((4, 5, 6, 3))
    cmyk = glint.color.convert(rgb, "rgb", "cmyk")
    assert cmyk.shape == (4, 5, 6, 4)
    assert np.allclose(glint.color.convert(cmyk, "cmyk", "rgb"), rgb, atol=1e-12)
    assert np.allclose(glint.color.convert(glint.color.convert(rgb, "rgb", "lab"), "lab", "rgb"), rgb, atol=1e-9)
    one = glint.color.convert(rgb[1, 2, 3], "rgb", "hsv")
    assert np.array_equal(one, glint.color.convert(rgb, "rgb", "hsv")[1, 2, 3])


def test_color_convert_errors():
    with pytest.raises(ValueError, match="unknown colour space 'yuv'"):
        glint.color.convert(np.zeros(3), "yuv", "rgb")
    with pytest.raises(ValueError, match="last axis must be 4"):
        glint.color.convert(np.zeros((2, 3)), "cmyk", "rgb")


def color_text(space, values):
    """glint color's text for numbers: at most 6 decimals, no trailing zeros (color::format_number)."""
    def number(value):
        text = f"{value:.6f}".rstrip("0").rstrip(".")
        return "0" if text == "-0" else text
    return space + ":" + ",".join(number(v) for v in values)


# Outside the sRGB gamut (fitted for the RGB-based targets, as the CLI fits
# them), an illegal CMYK (saturated), a spectral colour, and one inside.
OUT_OF_GAMUT = [("lab", [50, 80, -100]), ("lab", [90, -100, 90]), ("xyz", [0.2, 0.6, 0.05]),
                ("xyz", [1.5, 1.5, 1.5]), ("wavelength", [510]), ("cmyk", [0.5, 0.2, 0, 0.8]),
                ("rgb8", [12, 200, 255]), ("rgb", [0.3, 0.2, 0.4])]


@pytest.mark.parametrize("source, value", OUT_OF_GAMUT)
@pytest.mark.parametrize("target", ["rgb", "cmyk", "cmy", "hsv", "hsl", "rgb8", "rgb16", "srgb-linear", "xyz",
                                    "lab"])
def test_color_convert_equals_cli_text_with_gamut_fitting(cli, source, value, target):
    expected = cli("color", color_text(source, value), "--to", target).stdout.strip()
    ours = glint.color.convert(np.array(value, dtype=float), source, target)
    assert color_text(target, ours) == expected


def test_color_convert_fits_every_colour_of_an_array_as_the_cli_does(cli):
    values = np.array([v for s, v in OUT_OF_GAMUT if s == "lab"] * 3, dtype=float).reshape(3, 2, 3)
    cmyk = glint.color.convert(values, "lab", "cmyk")
    assert cmyk.shape == (3, 2, 4) and cmyk.min() >= 0 and cmyk.max() <= 1
    for index in np.ndindex(3, 2):
        assert color_text("cmyk", cmyk[index]) == cli("color", color_text("lab", values[index]), "--to",
                                                       "cmyk").stdout.strip()


@pytest.mark.parametrize("source, good, value", [
    ("rgb", [0, 0, 0], [1.5, 0, 0]), ("wavelength", [550], [900]), ("rgb8", [0, 0, 0], [12.5, 0, 0]),
    ("lab", [0, 0, 0], [100, -200, 200])])
def test_color_convert_refuses_what_the_cli_refuses_with_its_message(cli, source, good, value):
    text = color_text(source, value)
    done = cli("color", text, "--to", "rgb", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        glint.color.convert(np.array([good, value], dtype=float), source, "rgb")
    # The CLI names the value it read, Python the colour's place in the array.
    assert str(raised.value) == done.stderr.strip().replace("glint: color: " + text, "color.convert: values[1]")


def test_color_convert_has_no_numbers_for_hex_or_wavelength_targets():
    with pytest.raises(ValueError, match="hex is text"):
        glint.color.convert(np.zeros(3), "rgb", "hex")
    with pytest.raises(ValueError, match="wavelength is an input space only"):
        glint.color.convert(np.zeros(3), "rgb", "wavelength")
