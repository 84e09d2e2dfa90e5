"""glint.mandelbrot, glint.julia and glint.colorize against `glint mandelbrot` / `glint julia`."""

import numpy as np
import pytest

import glint
from conftest import read_npy

DEEP_RE = "-0.743643887037158704752191506114774"
DEEP_IM = "0.131825904205311970493132056385139"


def cli_escape(cli, tmp_path, command, *args):
    png, counts = tmp_path / "cli.png", tmp_path / "cli.npy"
    cli(command, *args, "-o", png, "--counts", counts, "-q")
    return png.read_bytes(), read_npy(counts)


def test_mandelbrot_counts_and_colors_match_cli(cli, tmp_path):
    png, counts = cli_escape(cli, tmp_path, "mandelbrot", "--size", "48x32", "--iterations", "100", "--bands")
    ours = glint.mandelbrot(size=(48, 32), iterations=100)
    assert ours.dtype == np.uint32 and ours.shape == (32, 48)
    assert np.array_equal(ours, counts)
    assert (ours == 0xFFFFFFFF).any() and (ours < 100).any()
    image = glint.colorize(ours, bands=True)
    image.save(tmp_path / "ours.png")
    assert (tmp_path / "ours.png").read_bytes() == png


def test_default_coloring_matches_cli(cli, tmp_path):
    # The CLI's default colours the smooth counts over the view's range; colorize does the same given them.
    png, counts = cli_escape(cli, tmp_path, "mandelbrot", "--size", "48x32", "--iterations", "100")
    ours, smooth = glint.mandelbrot(size=(48, 32), iterations=100, smooth=True)
    assert np.array_equal(ours, counts)
    glint.colorize(ours, smooth=smooth).save(tmp_path / "ours.png")
    assert (tmp_path / "ours.png").read_bytes() == png
    glint.colorize(ours, bands=True).save(tmp_path / "bands.png")
    assert (tmp_path / "bands.png").read_bytes() != png


def test_counts_are_not_copied():
    counts = glint.mandelbrot(size=(16, 8), iterations=50)
    assert not counts.flags.owndata and counts.base is not None
    assert counts.flags.c_contiguous


def test_deep_view_from_decimal_strings(cli, tmp_path):
    args = ["--re", DEEP_RE, "--im", DEEP_IM, "--zoom", "1e18", "--iterations", "20000", "--size", "24x16"]
    _, counts = cli_escape(cli, tmp_path, "mandelbrot", *args)
    ours = glint.mandelbrot(DEEP_RE, DEEP_IM, "1e18", 20000, size=(24, 16))
    assert np.array_equal(ours, counts)
    assert len(np.unique(ours)) > 4


@pytest.mark.parametrize("flags", [["--smooth"], ["--distance"], ["--smooth", "--distance"], ["--equalize"],
                                   ["--smooth", "--cycle", "40", "--palette", "ocean"], ["--cycle", "40"],
                                   ["--bands", "--cycle", "40"], ["--bands", "--distance"], []])
def test_smooth_distance_and_coloring_match_cli(cli, tmp_path, flags):
    png, counts = cli_escape(cli, tmp_path, "mandelbrot", "--size", "40x30", "--zoom", "2", *flags)
    smooth = "--bands" not in flags
    distance = "--distance" in flags
    result = glint.mandelbrot(zoom="2", size=(40, 30), smooth=smooth, distance=distance)
    parts = list(result) if isinstance(result, tuple) else [result]
    assert len(parts) == 1 + smooth + distance
    assert np.array_equal(parts[0], counts)
    for extra in parts[1:]:
        assert extra.dtype == np.float32 and extra.shape == (30, 40)
    cycle = float(flags[flags.index("--cycle") + 1]) if "--cycle" in flags else 0
    if "--smooth" in flags and "--equalize" not in flags and cycle == 0:
        cycle = 256  # --smooth alone: one trip through the palette's 256 entries
    palette = flags[flags.index("--palette") + 1] if "--palette" in flags else "fire"
    image = glint.colorize(parts[0], palette, smooth=parts[1] if smooth else None,
                           distance=parts[-1] if distance else None, equalize="--equalize" in flags, cycle=cycle,
                           bands="--bands" in flags)
    image.save(tmp_path / "ours.png")
    assert (tmp_path / "ours.png").read_bytes() == png


def test_julia_matches_cli(cli, tmp_path):
    png, counts = cli_escape(cli, tmp_path, "julia", "--c", "-0.8,0.156", "--size", "40x30", "--formula", "minus",
                             "--power", "3", "--bands")
    ours = glint.julia((-0.8, 0.156), size=(40, 30), formula="minus", power=3, threads=2)
    assert np.array_equal(ours, counts)
    glint.colorize(ours, power=3, bands=True).save(tmp_path / "ours.png")
    assert (tmp_path / "ours.png").read_bytes() == png


@pytest.mark.parametrize("command, args, kwargs", [
    ("mandelbrot", ["--zoom", "abc"], {"zoom": "abc"}),
    ("mandelbrot", ["--zoom", "-1"], {"zoom": "-1"}),
    ("mandelbrot", ["--power", "1"], {"power": 1}),
    ("mandelbrot", ["--size", "0x10"], {"size": (0, 10)}),
    ("mandelbrot", ["--iterations", "0"], {"iterations": 0}),
])
def test_errors_carry_the_cli_message(cli, tmp_path, command, args, kwargs):
    done = cli(command, *args, "-o", tmp_path / "x.png", "-q", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        glint.mandelbrot(**kwargs)
    # The CLI names its flags (--iterations), Python its keywords (iterations).
    assert "glint: " + str(raised.value) == done.stderr.strip().replace(": --", ": ")


@pytest.mark.parametrize("command, args, call", [
    ("mandelbrot", ["--formula", "times"], lambda: glint.mandelbrot(formula="times")),
    ("mandelbrot", ["--wide-precision", "on"], lambda: glint.mandelbrot(wide_precision="on")),
    ("mandelbrot", ["--size", "99999x48"], lambda: glint.mandelbrot(size=(99999, 48))),
    ("mandelbrot", ["--re", "-0.7x5"], lambda: glint.mandelbrot(re="-0.7x5")),
    ("mandelbrot", ["--zoom", "1e200000"], lambda: glint.mandelbrot(zoom="1e200000")),
    ("mandelbrot", ["--power", "65"], lambda: glint.mandelbrot(power=65)),
    ("julia", ["--c", "x,0"], lambda: glint.julia(("x", 0))),
    ("julia", ["--c", "-0.8,0.156", "--formula", "minus", "--power", "99"],
     lambda: glint.julia((-0.8, 0.156), formula="minus", power=99)),
])
def test_settings_are_refused_with_the_cli_message(cli, tmp_path, command, args, call):
    done = cli(command, *args, "-o", tmp_path / "x.png", "-q", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        call()
    # The CLI names its flags (--wide-precision), Python its keywords (wide_precision).
    cli_message = done.stderr.strip().removeprefix("glint: ")
    assert str(raised.value) == cli_message.replace("--wide-precision", "wide_precision").replace(": --", ": ")


def test_colorize_cycle_is_refused_with_the_cli_message(cli, tmp_path):
    done = cli("mandelbrot", "--cycle", "2e9", "-o", tmp_path / "x.png", "-q", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        glint.colorize(glint.mandelbrot(size=(8, 8), iterations=20), cycle=2e9)
    assert str(raised.value) == done.stderr.strip().replace("glint: mandelbrot: --", "colorize: ")


def test_bad_julia_c_and_options():
    with pytest.raises(ValueError, match="julia: c: expected RE,IM"):
        glint.julia(("x", 0))
    with pytest.raises(ValueError, match="formula: expected plus or minus"):
        glint.mandelbrot(formula="times")
    with pytest.raises(ValueError, match="wide_precision: expected auto, off or sensitive"):
        glint.mandelbrot(wide_precision="on")


def test_colorize_errors():
    counts = glint.mandelbrot(size=(8, 8), iterations=20)
    with pytest.raises(ValueError, match="colorize: palette"):
        glint.colorize(counts, "plaid")
    with pytest.raises(ValueError, match="smooth must have the counts' shape"):
        glint.colorize(counts, smooth=np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError, match="2-d"):
        glint.colorize(counts.ravel())
    with pytest.raises(ValueError, match="colorize: bands: cannot be combined"):
        glint.colorize(counts, bands=True, equalize=True)
    with pytest.raises(ValueError, match="smooth colouring needs a field rendered with smooth values"):
        glint.colorize(counts, cycle=40)
