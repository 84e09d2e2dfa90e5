"""Fixtures for the explorer's browser tests: a `glint serve` on a free port,
a headless Chromium through chromedriver, the command line for comparison,
and a screenshot of the page for every failing test."""

import os
import re
import shutil
import struct
import subprocess
import tempfile
import time
import zlib

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CLI = os.environ.get("GLINT_CLI", "build/apps/glint/glint")
OUTPUT = os.environ.get("GLINT_BROWSER_OUTPUT", tempfile.gettempdir())


def decode_png(data):
    """RGB rows of an 8-bit RGB or RGBA PNG, non-interlaced: (width, height, bytes)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, idat, width, height, channels = 8, b"", 0, 0, 0
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(line) if channels == 3 else bytes(b for j, b in enumerate(line) if j % 4 != 3))
        previous = line
    return width, height, b"".join(rows)


def cli_arguments(query):
    """`glint mandelbrot` / `julia` options for a picture query (the page's names)."""
    args = []
    for key, value in query:
        if key in ("bands", "smooth", "equalize", "distance"):
            if value == "1":
                args.append("--" + key)
        else:
            args += ["--" + key, value]
    return args


def cli_picture(command, query, name):
    path = os.path.join(OUTPUT, name + ".cli.png")
    run = subprocess.run([CLI, command, *cli_arguments(query), "-o", path, "-q"], capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    with open(path, "rb") as f:
        return decode_png(f.read())


def cli_message(args):
    run = subprocess.run([CLI, *args, "-o", os.path.join(OUTPUT, "refused.png"), "-q"], capture_output=True,
                         text=True, timeout=60)
    assert run.returncode == 2
    return run.stderr.strip().removeprefix("glint: ")


@pytest.fixture(scope="session")
def root_folder():
    folder = tempfile.mkdtemp(prefix="glint-browser-root-")
    with open(os.path.join(folder, "seahorse.kfr"), "w", newline="") as f:
        f.write("Re: -0.7436438870371587\r\nIm: 0.1318259042053119\r\nZoom: 2E5\r\nIterations: 1200\r\n"
                "IterDiv: 1.000000\r\nSmooth: 1\r\n")
    source = os.environ.get("GLINT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
    shutil.copy(os.path.join(source, "examples", "showcase.json"), folder)
    return folder


@pytest.fixture(scope="session")
def server(root_folder):
    process = subprocess.Popen([CLI, "serve", "--port", "0", "--root", root_folder], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    line = process.stdout.readline()
    match = re.search(r"http://\S+", line)
    assert match, "glint serve printed no address: " + line + process.stderr.read()
    yield match.group(0)
    process.terminate()
    process.wait(timeout=30)


@pytest.fixture(scope="session")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1100,800", "--force-device-scale-factor=1", "--force-color-profile=srgb"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_script_timeout(120)
    yield driver
    driver.quit()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.when == "call" and report.failed and "browser" in item.funcargs:
        path = os.path.join(OUTPUT, item.name + ".failed.png")
        item.funcargs["browser"].save_screenshot(path)
        report.sections.append(("screenshot", path))


def wait_for(browser, condition, seconds=180):
    end = time.time() + seconds
    while time.time() < end:
        value = browser.execute_script(condition)
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError("timed out waiting for: " + condition)
