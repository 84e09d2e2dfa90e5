#!/usr/bin/python3
"""The explorer's milestones as the page sees them: headless Chromium (Debian's
chromium, chromium-driver and python3-selenium) loads `glint serve`'s page at
a view, zooms in with the wheel, and reads the times the page records with
performance.now() after each view change (window.glintExplorer.timings):
the preview drawn, the first tile drawn, the full picture drawn (and when
its record had come in).

    /usr/bin/python3 bench/serve/browser_bench.py GLINT [RUNS=3] [LOCATION...]

GLINT is the glint binary; each LOCATION is a location file (default: the
whole set, and 1e14.txt and 1e50.txt of ../shared/mandelbrot where present).
The canvas is 740 x 710 pixels (a 1100 x 800 window)."""

import os
import re
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
from selenium.webdriver.common.by import By

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "..", "shared", "mandelbrot")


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
    print(f"{name} ({what}): preview {ms(t['preview'])}, first tile {ms(t['firstTile'])} "
          f"({t['tiles']} tiles), full picture {ms(t['picture'])} (its record in at {ms(t['pictureArrived'])})",
          flush=True)


def location_query(path):
    keys = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.partition(":")
            keys[key.strip().lower()] = value.strip()
    return f"?re={keys['re']}&im={keys['im']}&zoom={keys['zoom']}&iterations={keys['iterations']}"


def main():
    glint = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    locations = sys.argv[3:] or [p for p in (os.path.join(SHARED, n) for n in ("1e14.txt", "1e50.txt"))
                                 if os.path.exists(p)]
    views = [("whole set", "")] + [(os.path.basename(p), location_query(p)) for p in locations]
    server = subprocess.Popen([glint, "serve", "--port", "0", "--time-limit", "3600"], stdout=subprocess.PIPE,
                              text=True)
    address = re.search(r"http://\S+", server.stdout.readline()).group(0)
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1100,800", "--force-device-scale-factor=1"):
        options.add_argument(argument)
    browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        for name, query in views:
            for _ in range(runs):
                browser.get(address + query)
                show(name, "page load", next_timings(browser, 0))
                count = pictures(browser)
                canvas = browser.find_element(By.ID, "picture")
                ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(canvas, 40, -30), 0, -100).perform()
                show(name, "wheel zoom x2", next_timings(browser, count))
    finally:
        browser.quit()
        server.terminate()
        server.wait(timeout=30)


if __name__ == "__main__":
    main()
