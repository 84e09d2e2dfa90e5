"""The Python module's overhead, against the same calls through the C++ API.

  PYTHONPATH=build/release/python /usr/bin/python3 bench/python/bench_python.py [--repeats N]

Prints, for a scene render, the median time through glint.render and through
the C++ API (scene::load_scene + scene::render_scene timed inside the module,
no Python in between) and their ratio, which issue 20 wants within 1.05; and
for mandelbrot, that the counts come back without a copy (the array is a view
of the render's own buffer) and the time of the call against the render alone.
"""

import argparse
import statistics
import time
from pathlib import Path

import glint
from glint import _glint

ROOT = Path(__file__).resolve().parents[2]


def median_seconds(call, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--scene", default=str(ROOT / "examples/showcase.json"))
    parser.add_argument("--size", default="640x480")
    args = parser.parse_args()
    width, height = map(int, args.size.split("x"))

    glint.render(args.scene, size=(width, height))  # warm caches and the thread pool
    python = median_seconds(lambda: glint.render(args.scene, size=(width, height)), args.repeats)
    cpp = statistics.median(_glint._render_seconds(args.scene, (width, height), None, 0, args.repeats))
    ratio = python / cpp
    print(f"render {Path(args.scene).name} {width}x{height}: Python {python * 1e3:.2f} ms, "
          f"C++ API {cpp * 1e3:.2f} ms, ratio {ratio:.3f} ({'within' if ratio <= 1.05 else 'OVER'} 1.05)")

    counts = glint.mandelbrot(size=(1024, 1024), iterations=1000)
    no_copy = not counts.flags.owndata and type(counts.base).__name__ == "PyCapsule"
    whole = median_seconds(lambda: glint.mandelbrot(size=(1024, 1024), iterations=1000), args.repeats)
    copied = median_seconds(lambda: glint.mandelbrot(size=(1024, 1024), iterations=1000).copy(), args.repeats)
    print(f"mandelbrot 1024x1024: counts {'without a copy' if no_copy else 'COPIED'} (a view of the render's "
          f"buffer), {whole * 1e3:.2f} ms per call; with one copy added {copied * 1e3:.2f} ms")
    return 0 if ratio <= 1.05 and no_copy else 1


if __name__ == "__main__":
    raise SystemExit(main())
