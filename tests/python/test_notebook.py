"""Runs examples/notebooks/course-figures.ipynb with a plain runner (its code
cells in order, in one namespace, from the notebook's folder) and checks the
figures it leaves behind."""

import json

import numpy as np
import pytest

import glint

NOTEBOOK = "examples/notebooks/course-figures.ipynb"


@pytest.fixture(scope="module")
def figures():
    from conftest import SOURCE_DIR

    path = SOURCE_DIR / NOTEBOOK
    notebook = json.loads(path.read_text())
    namespace = {"__name__": "__notebook__"}
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(path.parent)
        for cell in notebook["cells"]:
            if cell["cell_type"] == "code":
                exec(compile("".join(cell["source"]), str(path), "exec"), namespace)
    return namespace, notebook


def test_stored_without_outputs(figures):
    _, notebook = figures
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            assert cell["outputs"] == [] and cell["execution_count"] is None


def test_mandelbrot_figure_is_the_clis(figures, cli, tmp_path):
    namespace, _ = figures
    image = namespace["mandelbrot_figure"]
    assert isinstance(image, glint.Image) and image.shape == (320, 480, 3)
    cli("mandelbrot", "--re", "0.75", "--im", "0", "--formula", "minus", "--size", "480x320", "--bands", "-q",
        "-o", tmp_path / "cli.png")
    assert image._repr_png_() == (tmp_path / "cli.png").read_bytes()


def test_figures_shapes_and_values(figures):
    ns, _ = figures
    assert ns["deep_figure"].shape == (240, 320, 3) and ns["deep_smooth"].dtype == np.float32
    assert len(np.unique(ns["deep_counts"])) > 50
    assert ns["julia_figure"].shape == (240, 320, 3)
    assert ns["koch_segments"] == {0: 4, 1: 20, 2: 100, 3: 500}
    assert 1.3 < ns["koch_dimension"] < 1.6
    assert abs(ns["terrain_fit"]["dimension"] - 2.2) < 0.15
    assert ns["terrain_figure"].shape == (257, 257, 3)
    assert ns["cube_figure"].shape == (320, 320, 3)
    assert ns["purple_models"]["cmyk"] == [0.1, 0.2, 0.0, 0.6]  # the course's K = 1 - max, C = 1 - R - K
    assert ns["teapot_shape"][0][1] == 3 and ns["teapot_shape"][1][0] > 1000
    planet = ns["planet_figure"]
    assert planet.shape == (320, 320, 3)
    assert planet[0, 0].tolist() == [0, 0, 0] and planet[160, 160].max() > 0
