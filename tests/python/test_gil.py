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


@pytest.mark.parametrize("name", ["render", "mandelbrot", "terrain"])
def test_python_runs_during_a_long_call(source_dir, name):
    calls = {
        "render": lambda: glint.render(source_dir / SCENE, size=(400, 300), samples=4, threads=1),
        "mandelbrot": lambda: glint.mandelbrot(size=(400, 300), zoom="3", iterations=20000, threads=1),
        "terrain": lambda: glint.terrain("spectral", 2.2, 1024, 5, threads=1),
    }
    ticks, elapsed, _ = python_ticks_during(calls[name])
    assert elapsed > 0.05, "the call is too short to tell"
    # With the GIL held, the main thread would stand still until the call returned.
    assert ticks > 1000 * elapsed


def test_two_threads_render_at_once(source_dir):
    def long_call():
        return glint.mandelbrot(size=(400, 300), zoom="3", iterations=20000, threads=1)

    def short_call():
        return glint.render(source_dir / SCENE, size=(100, 75), threads=1)

    alone = [long_call(), short_call()]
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
