"""glint.render and glint.Image against `glint render`."""

import json

import numpy as np
import pytest

import glint

SCENE = {
    "image": {"width": 40, "height": 30, "background": [0.2, 0.2, 0.25]},
    "camera": {"eye": [2.2, 1.8, 2.6], "center": [0, 0, 0], "fovy": 35},
    "lights": [{"position": [3, 4, 5]}],
    "objects": [{"type": "sphere", "radius": 0.8, "material": {"diffuse": [0.8, 0.3, 0.2]}}],
}


def cli_render(cli, tmp_path, scene_path, *args):
    out = tmp_path / "cli.png"
    cli("render", scene_path, "-o", out, *args)
    return out.read_bytes()


def png_of(image, tmp_path):
    path = tmp_path / "python.png"
    image.save(path)
    return path.read_bytes()


def test_path_matches_cli_bytes(cli, tmp_path, source_dir):
    scene = source_dir / "examples/color/rgb_cube.json"
    image = glint.render(scene, size=(64, 48), samples=1)
    assert isinstance(image, glint.Image) and isinstance(image, np.ndarray)
    assert image.dtype == np.uint8 and image.shape == (48, 64, 3)
    assert png_of(image, tmp_path) == cli_render(cli, tmp_path, scene, "--size", "64x48", "--samples", "1")


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_dict_and_text_match_cli_bytes(cli, tmp_path, shading):
    scene_path = tmp_path / "scene.json"
    scene_path.write_text(json.dumps(SCENE))
    expected = cli_render(cli, tmp_path, scene_path, "--shading", shading, "--samples", "2")
    from_dict = glint.render(SCENE, shading=shading, samples=2, threads=1)
    from_text = glint.render(json.dumps(SCENE), shading=shading, samples=2)
    assert from_dict.shape == (30, 40, 3)
    assert png_of(from_dict, tmp_path) == expected
    assert np.array_equal(from_dict, from_text)


def test_repr_png_is_the_png(tmp_path):
    image = glint.render(SCENE)
    png = image._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    assert png == png_of(image, tmp_path)


def test_json_syntax_error_has_line_and_column(cli, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{\n  "camera": {,\n}\n')
    message = cli("render", bad, "-o", tmp_path / "x.png", check=False).stderr.strip()
    with pytest.raises(ValueError) as raised:
        glint.render(bad)
    assert message == "glint: " + str(raised.value)
    assert str(raised.value).startswith(f"{bad}:2:")


def test_bad_value_names_the_key_path(cli, tmp_path):
    scene = dict(SCENE, objects=[{"type": "sphere", "radius": -1}])
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    message = cli("render", path, "-o", tmp_path / "x.png", check=False).stderr.strip()
    with pytest.raises(ValueError) as raised:
        glint.render(path)
    assert message == "glint: " + str(raised.value)
    assert "objects[0].radius" in str(raised.value)
    with pytest.raises(ValueError, match=r"^<scene>: objects\[0\]\.radius"):
        glint.render(scene)


def test_missing_file():
    with pytest.raises(ValueError, match="no-such-scene.json"):
        glint.render("no-such-scene.json")


@pytest.mark.parametrize(
    "options, message",
    [({"size": (0, 10)}, "size: 0x10 is outside"), ({"samples": 0}, "samples: expected 1 to 8"),
     ({"shading": "toon"}, "shading: expected flat, gouraud or phong")])
def test_bad_options(options, message):
    with pytest.raises(ValueError, match=message):
        glint.render(SCENE, **options)
