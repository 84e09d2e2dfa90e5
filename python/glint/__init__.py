"""glint from Python: scenes, escape-time sets, terrain, curves, colour and models.

Every function calls the same C++ API as the glint command line, so results
match the CLI's byte for byte; bad input raises ValueError with the CLI's
message (file:line:column or the scene key's path). Renders release the GIL,
and threads= (0: all cores) sets how many cores a call uses.
"""

import json
import os
import tempfile

import numpy as np

from . import _glint
from ._glint import Model, color, curve, dimension, terrain

__all__ = ["Image", "render", "mandelbrot", "julia", "colorize", "terrain", "dimension", "curve", "color",
           "Model", "read_model", "mesh", "write_mesh", "planet", "read_png", "write_png"]


def read_png(path):
    """Reads any PNG -> uint8 or uint16 (H, W, channels)."""
    return _glint.read_png(os.fspath(path))


def write_png(path, pixels):
    """Writes a uint8 array (H, W, channels) as a PNG, as the CLI writes its images."""
    _glint.write_png(os.fspath(path), np.ascontiguousarray(pixels, dtype=np.uint8))


class Image(np.ndarray):
    """A uint8 array (H, W, channels) that shows itself as a PNG in a notebook."""

    def __new__(cls, pixels):
        return np.asarray(pixels, dtype=np.uint8).view(cls)

    def save(self, path):
        """Writes the image as a PNG, as the CLI's -o does."""
        write_png(path, self.view(np.ndarray))

    def _repr_png_(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "image.png")
            self.save(path)
            with open(path, "rb") as png:
                return png.read()


def render(scene, size=None, samples=None, shading=None, threads=0):
    """Renders a scene (docs/scene-format.md) -> Image, uint8 (H, W, 3 or 4).

    scene: a dict, JSON text, or a path to a scene file. size: (width, height)
    overriding the scene's; samples: N for N x N supersampling; shading:
    "flat", "gouraud" or "phong" for every object. A dict or text's relative
    paths are taken from the current directory.
    """
    path = text = None
    name = "<scene>"
    if isinstance(scene, dict):
        text = json.dumps(scene)
    elif isinstance(scene, str) and scene.lstrip().startswith("{"):
        text = scene
    else:
        path = os.fspath(scene)
    if size is not None:
        size = (int(size[0]), int(size[1]))
    return Image(_glint._render(path, text, name, os.getcwd(), size, samples, shading, threads))


def _escape(julia, re, im, zoom, c, iterations, size, formula, power, smooth, distance, wide_precision, threads):
    # The CLI's option texts (--c RE,IM, --size WxH), checked by the same library code.
    c_text = f"{c[0]},{c[1]}" if julia else ""
    counts, smooth_values, distances = _glint._escape_time(
        julia, str(re), str(im), str(zoom), c_text, int(iterations), f"{int(size[0])}x{int(size[1])}", formula,
        power, smooth, distance, wide_precision, threads)
    extra = ([smooth_values] if smooth else []) + ([distances] if distance else [])
    return (counts, *extra) if extra else counts


def mandelbrot(re="-0.75", im="0", zoom="1", iterations=256, size=(512, 512), *, formula="plus", power=2,
               smooth=False, distance=False, wide_precision="auto", threads=0):
    """Escape counts of the Mandelbrot set -> uint32 (H, W), never escaped = 0xffffffff.

    The CLI's view: the centre re + i im and the zoom as decimals of any
    length (strings keep deep views exact), the image's height spanning
    4/zoom. With smooth=True and/or distance=True, returns a tuple
    (counts, smooth, distance) holding the float32 (H, W) arrays asked for.
    The counts are the render's own buffer (no copy).
    """
    return _escape(False, re, im, zoom, None, iterations, size, formula, power, smooth, distance, wide_precision,
                   threads)


def julia(c, re="0", im="0", zoom="1", iterations=256, size=(512, 512), *, formula="plus", power=2, smooth=False,
          distance=False, wide_precision="auto", threads=0):
    """Escape counts of the Julia set of c = (re, im), as mandelbrot() returns them."""
    return _escape(True, re, im, zoom, c, iterations, size, formula, power, smooth, distance, wide_precision,
                   threads)


def colorize(counts, palette="fire", *, smooth=None, distance=None, equalize=False, cycle=0, power=2, bands=False):
    """Colours escape counts as `glint mandelbrot` does -> Image (H, W, 3).

    By default, as the CLI's default: the smooth counts (the counts if smooth
    is None) over the view's own range, palette position
    log(1 + mu - min) / log(1 + range). smooth: the smooth counts;
    distance: the distance estimates (--distance shading); equalize:
    --equalize; cycle: smooth cycling every `cycle` iterations (the CLI's
    --smooth is cycle=256, the palette's size); bands: --bands.
    """
    return Image(_glint._colorize(counts, palette=palette, smooth=smooth, distance=distance, equalize=equalize,
                                  cycle=cycle, power=power, bands=bands))


def read_model(path):
    """Reads a model (OBJ by glint's reader, other formats by Assimp) -> Model.

    vertices, normals, texcoords and colors are (N, 3|2|4) float32 views of
    the mesh (no copy); faces are its polygons as triangles (M, 3); groups,
    objects and materials are lists of dicts. Missing MTL or texture files
    are listed in model.warnings.
    """
    return _glint.read_model(os.fspath(path))


def mesh(type, threads=0, **params):
    """Builds a scene object type as `glint mesh TYPE --PARAM VALUE ...` does -> Model.

    Parameters are named like the scene keys (docs/scene-format.md), e.g.
    glint.mesh("sphere", radius=2, slices=12).
    """
    return _glint._mesh(type, json.dumps(params), threads)


def write_mesh(path, model, ascii=False):
    """Writes a Model as `glint mesh -o` does: .obj (with .mtl), .ply (binary unless ascii), .stl or .svg."""
    _glint._write_mesh(os.fspath(path), model, ascii)


def planet(seed=1, ocean=0.7, dimension=2.2, clouds=0.4, atmosphere=True, relief=0.03, snow_line=0.75,
           subdivisions=7, size=(800, 800), samples=2, threads=0):
    """Renders a fractal planet as `glint planet` does -> Image (docs/planets.md).

    The same scene as the CLI's: the planet (radius 1) seen from a little above
    its equator, lit from the left, on black.
    """
    scene = {
        "image": {"width": int(size[0]), "height": int(size[1]), "background": [0, 0, 0], "samples": samples},
        "camera": {"eye": [0, 1.1, 3.6], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 36, "near": 0.5, "far": 10},
        "lighting": {"ambient": [0.04, 0.04, 0.05, 1]},
        "lights": [{"position": [-1, 0.35, 0.55, 0], "diffuse": [1, 0.97, 0.92, 1]}],
        "objects": [{"type": "planet", "seed": seed, "ocean": ocean, "dimension": dimension, "snowLine": snow_line,
                     "relief": relief, "subdivisions": subdivisions, "clouds": clouds, "atmosphere": atmosphere}],
    }
    return render(scene, threads=threads)
