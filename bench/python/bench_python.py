"""The Python module against the C++ API, alternately, in one run.

  bench/python/run.sh BUILD_DIR [--rounds N] [--scene PATH] [--size WxH] [--threads N]

(run.sh builds what is needed and runs this with PYTHONPATH=BUILD_DIR/python.)
Each round renders the scene once through glint.render and once through
glint_bench_python_peer (scene::load_scene + scene::render_scene in C++, a
process started once and kept warm), in alternating order, and the same for
glint.mandelbrot against escape::render_escape_time. Prints the machine, the
load average before and after, every median and the ratio Python / C++,
which issue 20 wants at most 1.05; checks that both renders give the same
bytes; prints the binding's fixed cost per call (a whole glint.mandelbrot
call around a 1-pixel render), which bounds what Python adds to any render
however noisy the machine; prints the CPU time per call of both processes, which says whether both did the
same work even on a loaded machine; and measures that the mandelbrot counts come back
without a copy:
the array is a view of the render's own buffer (NumPy allocates nothing for
it, by tracemalloc, which sees every NumPy data allocation) and a copy added
to the call is slower by what a copy costs.
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

import glint

ROOT = Path(__file__).resolve().parents[2]


def machine():
    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return (f"{model}, {os.cpu_count()} logical CPUs ({usable} usable), {platform.system()} {platform.release()}, "
            f"Python {platform.python_version()}, NumPy {np.__version__}")


def load_average():
    return "load average " + ", ".join(f"{value:.2f}" for value in os.getloadavg()) + " (1, 5, 15 min)"


class Peer:
    """glint_bench_python_peer, one request and one answer a line."""

    def __init__(self, path):
        self.process = subprocess.Popen([path], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)

    def ask(self, *words):
        self.process.stdin.write(" ".join(map(str, words)) + "\n")
        answer = self.process.stdout.readline().strip()
        if answer.startswith("error:") or not answer:
            raise SystemExit(f"glint_bench_python_peer: {answer or 'no answer'}")
        return answer

    def close(self):
        self.process.stdin.close()
        self.process.wait()


def timed(call):
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def timed_with_cpu(call):
    """(elapsed, this process's CPU time over all its threads), in seconds."""
    start, cpu_start = time.perf_counter(), time.process_time()
    call()
    return time.perf_counter() - start, time.process_time() - cpu_start


def alternate(rounds, python_call, cpp_call):
    """Per round one Python and one C++ (wall, CPU) pair, the order swapped every round."""
    python, cpp = [], []

    def peer():
        return tuple(map(float, cpp_call().split()))

    for index in range(rounds):
        if index % 2 == 0:
            python.append(timed_with_cpu(python_call))
            cpp.append(peer())
        else:
            cpp.append(peer())
            python.append(timed_with_cpu(python_call))
    return python, cpp


def report(name, python, cpp):
    """Prints the wall and CPU medians; returns the ratio of the wall medians."""
    wall, cpu = ([p[k] for p in python] for k in (0, 1))
    cpp_wall, cpp_cpu = ([c[k] for c in cpp] for k in (0, 1))
    ratio = statistics.median(wall) / statistics.median(cpp_wall)
    paired = sorted(p / c for p, c in zip(wall, cpp_wall))
    cpu_ratio = statistics.median(cpu) / statistics.median(cpp_cpu)
    print(f"{name}: Python median {statistics.median(wall) * 1e3:.2f} ms (min {min(wall) * 1e3:.2f}), "
          f"C++ API median {statistics.median(cpp_wall) * 1e3:.2f} ms (min {min(cpp_wall) * 1e3:.2f}), "
          f"{len(wall)} rounds")
    print(f"{name}: CPU time per call (all threads) Python {statistics.median(cpu) * 1e3:.2f} ms, "
          f"C++ API {statistics.median(cpp_cpu) * 1e3:.2f} ms, ratio {cpu_ratio:.3f}")
    print(f"{name}: ratio Python / C++ {ratio:.3f} (of wall medians; per round {paired[0]:.3f} .. {paired[-1]:.3f}, "
          f"median {statistics.median(paired):.3f}): {'within' if ratio <= 1.05 else 'OVER'} 1.05")
    return ratio


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--peer", required=True, help="the glint_bench_python_peer program")
    parser.add_argument("--rounds", type=int, default=21)
    parser.add_argument("--scene", default=str(ROOT / "examples/showcase.json"))
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--mandelbrot-size", default="1024x1024")
    parser.add_argument("--iterations", type=int, default=1000)
    parser.add_argument("--threads", type=int, default=0, help="0: all cores")
    args = parser.parse_args()
    width, height = map(int, args.size.split("x"))
    mwidth, mheight = map(int, args.mandelbrot_size.split("x"))
    scene = str(Path(args.scene).resolve())

    print("machine:", machine())
    print("before:", load_average())
    peer = Peer(args.peer)

    def python_render():
        return glint.render(scene, size=(width, height), threads=args.threads)

    # Both warm (file cache, thread pool), and the same bytes from both.
    ours = python_render()
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "peer.rgb"
        peer.ask("pixels", scene, width, height, args.threads, raw)
        same = raw.read_bytes() == np.ascontiguousarray(ours).tobytes()
    print(f"render {Path(scene).name} {width}x{height}, threads {args.threads or 'all'}: "
          f"{'the same bytes' if same else 'DIFFERENT bytes'} through Python and C++")
    python, cpp = alternate(args.rounds, python_render,
                            lambda: peer.ask("render", scene, width, height, args.threads))
    render_ratio = report(f"render {Path(scene).name} {width}x{height}", python, cpp)

    def python_mandelbrot():
        return glint.mandelbrot(size=(mwidth, mheight), iterations=args.iterations, threads=args.threads)

    python_mandelbrot()
    python, cpp = alternate(args.rounds, python_mandelbrot,
                            lambda: peer.ask("mandelbrot", mwidth, mheight, args.iterations, args.threads))
    mandelbrot_ratio = report(f"mandelbrot {mwidth}x{mheight} {args.iterations} iterations", python, cpp)

    # Without a copy: the array does not own its data, which stays the
    # buffer the render filled (a capsule keeps it alive), and NumPy allocated
    # nothing of the counts' size during the call.
    tracemalloc.start()
    counts = python_mandelbrot()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    view = not counts.flags.owndata and type(counts.base).__name__ == "PyCapsule"
    buffer = counts.nbytes
    copied = statistics.median(timed(lambda: python_mandelbrot().copy()) for _ in range(max(3, args.rounds // 3)))
    plain = statistics.median(timed(python_mandelbrot) for _ in range(max(3, args.rounds // 3)))
    no_copy = view and peak < buffer // 10
    print(f"mandelbrot counts: {'a view of the render' if view else 'NOT a view'}'s buffer at "
          f"0x{counts.ctypes.data:x} ({buffer} bytes), owndata={counts.flags.owndata}; NumPy allocated at most "
          f"{peak} bytes during the call (a copy would be {buffer}): {'without a copy' if no_copy else 'COPIED'}")
    print(f"mandelbrot counts: call {plain * 1e3:.2f} ms; with one copy added {copied * 1e3:.2f} ms "
          f"(+{(copied - plain) * 1e3:.2f} ms, what returning a copy would cost)")
    # The binding's fixed cost: a whole call (settings checked, GIL released
    # and taken back, the array made) around a 1-pixel, 1-iteration render.
    calls = 2000
    start = time.perf_counter()
    for _ in range(calls):
        glint.mandelbrot(size=(1, 1), iterations=1, threads=1)
    fixed = (time.perf_counter() - start) / calls
    print(f"binding overhead: {fixed * 1e6:.1f} us per glint.mandelbrot call (1x1 pixel, 1 iteration, the render "
          f"included), {fixed / statistics.median(p[0] for p in python) * 100:.3f}% of the 1024x1024 call's median")
    peer.close()
    print("after:", load_average())
    ok = same and render_ratio <= 1.05 and mandelbrot_ratio <= 1.05 and no_copy
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
