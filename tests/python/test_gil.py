"""Every long call releases the GIL: Python code keeps running beside it, and
two threads render at once with the results they would get one at a time."""

import threading
import time

import numpy as np
import pytest

import glint

SCENE = "examples/color/rgb_cube.json"


def python_ticks_during(call):
    """Runs call() on a thread and counts loop turns the main thread makes meanwhile."""
    done = threading.Event()
    result = {}

    def work():
        result["value"] = call()
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    ticks = 0
    started = time.perf_counter()
    while not done.is_set():
        ticks += 1
    elapsed = time.perf_counter() - started
    worker.join()
    return ticks, elapsed, result["value"]


def long_mandelbrot(scale):
    return lambda: glint.mandelbrot(size=(400 * scale, 300), zoom="3", iterations=20000, threads=1)


def slow_enough(make_call, seconds):
    """make_call(scale)'s call for the least scale of 1, 2, 4 ... 32 that takes
    `seconds` alone on this build (a Release build draws in a fraction of
    the sanitizer build's time), and its result."""
    scale = 1
    while True:
        call = make_call(scale)
        started = time.perf_counter()
        value = call()
        if time.perf_counter() - started >= seconds or scale == 32:
            return call, value
        scale *= 2


@pytest.mark.parametrize("name", ["render", "mandelbrot", "terrain"])
def test_python_runs_during_a_long_call(source_dir, name):
    makers = {
        "render": lambda scale: lambda: glint.render(source_dir / SCENE, size=(400 * scale, 300), samples=4,
                                                     threads=1),
        "mandelbrot": long_mandelbrot,
        "terrain": lambda scale: lambda: glint.terrain("spectral", 2.2, 1024 * min(scale, 8), 5, threads=1),
    }
    call, _ = slow_enough(makers[name], 0.1)
    ticks, elapsed, _ = python_ticks_during(call)
    assert elapsed > 0.05, "the call is too short to tell"
    # With the GIL held, the main thread would stand still until the call returned.
    assert ticks > 1000 * elapsed


def test_two_threads_render_at_once(source_dir):
    long_call, long_alone = slow_enough(long_mandelbrot, 0.2)

    def short_call():
        return glint.render(source_dir / SCENE, size=(100, 75), threads=1)

    alone = [long_alone, short_call()]
    results, finished = [None, None], []
    started = threading.Event()

    def run(index, call):
        if index == 0:
            started.set()
        else:
            started.wait()
            time.sleep(0.02)  # well inside the long call
        results[index] = call()
        finished.append(index)

    threads = [threading.Thread(target=run, args=(0, long_call)), threading.Thread(target=run, args=(1, short_call))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    # Had the long call held the GIL, the short one could not have started before it returned.
    assert finished == [1, 0]
    assert np.array_equal(results[0], alone[0]) and np.array_equal(results[1], alone[1])
