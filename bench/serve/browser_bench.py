#!/usr/bin/python3
"""The explorer's milestones as the page sees them: headless Chromium (Debian's
chromium, chromium-driver and python3-selenium) loads `glint serve`'s page at
a view, zooms in with the wheel, and reads the times the page records with
performance.now() after each view change (window.glintExplorer.timings):
the preview drawn, the first tile drawn, the full picture drawn (and when
the preview's and the picture's records had come in), beside the server's
own phases for that stream (its stats record: when its orbit and table were
ready and its preview sent, from the request's arrival).

    /usr/bin/python3 bench/serve/browser_bench.py GLINT [RUNS=3] [LOCATION...]

GLINT is the glint binary; each LOCATION is a location file (default: the
whole set, and 1e14.txt, 1e50.txt, 5e113.txt and 4e533.txt of
../shared/mandelbrot where present). Each run loads the view, then zooms by
the wheel ZOOMS times in a row (default 1), each at another point, waiting
for each picture: every zoom's preview can be drawn against the previous
view's orbit. The canvas is 740 x 710 pixels (a 1100 x 800 window).

With FRESH_SERVER=1, each page load is on a `glint serve` of its own, so
that it is a first view (no orbit kept from the run before: the time a
shared link or a loaded location file takes to preview).

With SPLIT_CPUS=1, Chromium (with this script and its driver) runs on the
first CPU and the server on the others: the browser on a machine of its
own, as on a student's computer, emulated on one machine (on 2 CPUs the
server has one). Otherwise they share every CPU, and a page load's own work
in Chromium (on the 2-core VM, 140-310 ms of CPU for a navigation to a
blank data: page) takes CPU time the server's first view needs.

Then the scene viewer's orbit: the mouse drags across the showcase scene
(examples/showcase.json at 640x480) for ORBIT_SECONDS (default 5), and the
frames the page decoded and drew in that time (its canvas's frame count)
are its frame rate; beside it, the same frames asked of /api/scene.png one
after another for as long, without a browser (the endpoint's rate)."""

import os
import re
import subprocess
import sys
import time
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
from selenium.webdriver.common.by import By

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "..", "shared", "mandelbrot")
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
ORBIT_SECONDS = float(os.environ.get("ORBIT_SECONDS", "5"))
ZOOMS = int(os.environ.get("ZOOMS", "1"))
FRESH_SERVER = os.environ.get("FRESH_SERVER", "0") == "1"
SPLIT_CPUS = os.environ.get("SPLIT_CPUS", "0") == "1"


def wait_for(browser, condition, seconds=3600):
    end = time.time() + seconds
    while time.time() < end:
        value = browser.execute_script(condition)
        if value:
            return value
        time.sleep(0.02)
    raise SystemExit("timed out waiting for: " + condition)


def pictures(browser):
    return browser.execute_script("return Number(document.getElementById('picture').dataset.pictures || 0)")


def next_timings(browser, count):
    wait_for(browser, "return document.body.dataset.state !== 'rendering' && "
                      f"Number(document.getElementById('picture').dataset.pictures || 0) > {count}")
    if browser.execute_script("return document.body.dataset.state") != "ready":
        raise SystemExit(browser.execute_script("return document.getElementById('message').textContent"))
    return browser.execute_script("return {...window.glintExplorer.timings}")


def show(name, what, t):
    def ms(value):
        return "-" if value is None else f"{value:.0f} ms"
    server = t.get("server") or {}
    print(f"{name} ({what}): preview {ms(t['preview'])} (its record in at {ms(t['previewArrived'])}), "
          f"first tile {ms(t['firstTile'])} "
          f"({t['tiles']} tiles), full picture {ms(t['picture'])} (its record in at {ms(t['pictureArrived'])}); "
          f"server, from the request: orbit {ms(server.get('orbitEnd'))}, its table {ms(server.get('orbit'))}, "
          f"preview sent {ms(server.get('previewSent'))}",
          flush=True)


def location_query(path):
    keys = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.partition(":")
            keys[key.strip().lower()] = value.strip()
    return f"?re={keys['re']}&im={keys['im']}&zoom={keys['zoom']}&iterations={keys['iterations']}"


def frames_drawn(browser):
    return browser.execute_script("return Number(document.getElementById('scene').dataset.frames || 0)")


def orbit_in_browser(browser, address):
    """Drags across the scene for ORBIT_SECONDS, 6 pixels every 16 ms (3
    degrees of yaw), back and forth; returns the frames drawn per second and
    the query of the last one."""
    browser.get(address + "scene.html")
    wait_for(browser, "return document.body.dataset.state === 'ready' && "
                      "Number(document.getElementById('scene').dataset.frames || 0) > 0", 120)
    canvas = browser.find_element(By.ID, "scene")
    before = frames_drawn(browser)
    start = time.time()
    step = 0
    while time.time() - start < ORBIT_SECONDS:
        chain = ActionChains(browser, duration=16).move_to_element(canvas).click_and_hold()
        for _ in range(30):
            chain.move_by_offset(6 if step % 60 < 30 else -6, 0)
            step += 1
        chain.release().perform()
    seconds = time.time() - start
    drawn = frames_drawn(browser) - before
    return drawn / seconds, browser.execute_script("return document.getElementById('scene').dataset.query")


def orbit_through_endpoint(address, query):
    """The same frames (the page's query for a frame while the mouse moves,
    3 degrees of yaw apart) asked one after another."""
    fields = dict(part.split("=", 1) for part in query.split("&"))
    frames, start = 0, time.time()
    while time.time() - start < ORBIT_SECONDS:
        fields["yaw"] = str(3 * frames % 360)
        with urllib.request.urlopen(address + "api/scene.png?" + "&".join(f"{k}={v}" for k, v in fields.items())) as r:
            r.read()
        frames += 1
    return frames / (time.time() - start)


def main():
    glint = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    names = ("1e14.txt", "1e50.txt", "5e113.txt", "4e533.txt")
    locations = sys.argv[3:] or [p for p in (os.path.join(SHARED, n) for n in names) if os.path.exists(p)]
    views = [("whole set", "")] + [(os.path.basename(p), location_query(p)) for p in locations]
    server_cpus = None
    if SPLIT_CPUS:
        cpus = sorted(os.sched_getaffinity(0))
        if len(cpus) < 2:
            raise SystemExit("SPLIT_CPUS=1 needs two CPUs or more")
        os.sched_setaffinity(0, {cpus[0]})  # this script, and so the driver and Chromium it starts
        server_cpus = set(cpus[1:])

    def start_server():
        started = subprocess.Popen([glint, "serve", "--port", "0", "--time-limit", "3600", "--root", EXAMPLES],
                                   stdout=subprocess.PIPE, text=True,
                                   preexec_fn=(lambda: os.sched_setaffinity(0, server_cpus)) if server_cpus else None)
        return started, re.search(r"http://\S+", started.stdout.readline()).group(0)

    def stop_server(running):
        running.terminate()
        running.wait(timeout=30)

    server, address = start_server()
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1100,800", "--force-device-scale-factor=1"):
        options.add_argument(argument)
    browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        for name, query in views:
            for _ in range(runs):
                if FRESH_SERVER:
                    stop_server(server)
                    server, address = start_server()
                browser.get(address + query)
                show(name, "first view on a fresh server" if FRESH_SERVER else "page load", next_timings(browser, 0))
                canvas = browser.find_element(By.ID, "picture")
                for zoom in range(ZOOMS):
                    count = pictures(browser)
                    # Points about the view, never its centre, as glint_bench_serve's zoom series.
                    x, y = (40, -30) if zoom % 2 == 0 else (-60, 45)
                    ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(canvas, x, y), 0, -100).perform()
                    show(name, "wheel zoom x2" + (f" #{zoom + 1}" if ZOOMS > 1 else ""), next_timings(browser, count))
        page_rate, query = orbit_in_browser(browser, address)
        endpoint_rate = orbit_through_endpoint(address, query)
        print(f"showcase 640x480 orbit, dragged for {ORBIT_SECONDS:g} s: {page_rate:.1f} frames/s decoded and drawn "
              f"in the page; {endpoint_rate:.1f} frames/s through /api/scene.png alone ({query})", flush=True)
    finally:
        browser.quit()
        stop_server(server)


if __name__ == "__main__":
    main()
