"""The scene viewer in headless Chromium: the wireframe toggle, the
shininess slider and a dragged light change the picture as `glint render`'s
--wireframe, --shininess and --light-position do, byte for byte, and so do
an orbiting drag and a scene file opened from the computer; clicking a
pixel shows the numbers `glint explain` prints for the same view (and
leaves serve-scene-explain.png, the screenshot in docs/serve.md)."""

import base64
import json
import os
import shutil
import subprocess
import tempfile
from urllib.parse import parse_qsl

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

from conftest import CLI, OUTPUT, decode_png, wait_for

FRAMES = "return Number(document.getElementById('scene').dataset.frames || 0)"


def open_viewer(browser, server):
    browser.get(server + "scene.html?scene=showcase.json")
    wait_for(browser, FRAMES + " >= 1 && document.getElementById('light').length > 1")


def next_frame(browser, after):
    wait_for(browser, f"return document.body.dataset.state === 'ready' && {FRAMES[7:]} > {after}")


def change(browser, script):
    """Runs `script` (which changes a control) and waits for the frame it asks for."""
    before = browser.execute_script(FRAMES)
    browser.execute_script(script)
    next_frame(browser, before)


def render_arguments(query):
    """`glint render` options for a scene picture query (the page's names)."""
    q = dict(parse_qsl(query))
    args = ["--size", q["size"], "--orbit", f"{q['yaw']},{q['pitch']}", "--dolly", q["dolly"],
            "--pan", f"{q['pan-x']},{q['pan-y']}"]
    for key in ("samples", "shading", "shininess", "light", "light-position"):
        if key in q:
            args += ["--" + key, q[key]]
    if q.get("wireframe") == "1":
        args.append("--wireframe")
    return args


def assert_same_as_cli(browser, root_folder, name, scene="showcase.json"):
    query = browser.execute_script("return document.getElementById('scene').dataset.query")
    url = browser.execute_script("return document.getElementById('scene').toDataURL('image/png')")
    page = decode_png(base64.b64decode(url.split(",", 1)[1]))
    path = os.path.join(OUTPUT, name + ".cli.png")
    run = subprocess.run([CLI, "render", os.path.join(root_folder, scene), *render_arguments(query),
                          "-o", path], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    with open(path, "rb") as f:
        cli = decode_png(f.read())
    assert page[:2] == cli[:2]
    if page[2] != cli[2]:
        differing = sum(1 for i in range(0, len(cli[2]), 3) if page[2][i:i + 3] != cli[2][i:i + 3])
        raise AssertionError(f"{differing} pixels differ from glint render {render_arguments(query)}")
    return page


def test_wireframe_and_shininess_draw_what_render_draws(browser, server, root_folder):
    open_viewer(browser, server)
    plain = assert_same_as_cli(browser, root_folder, "browser-scene-plain")
    change(browser, "document.getElementById('wireframe').click()")
    wire = assert_same_as_cli(browser, root_folder, "browser-scene-wireframe")
    assert wire != plain
    change(browser, "document.getElementById('wireframe').click()")
    change(browser, "document.getElementById('shininess-on').click()")
    change(browser, "const s = document.getElementById('shininess'); s.value = '4';"
                    "s.dispatchEvent(new Event('input'))")
    assert "shininess=4" in browser.execute_script("return document.getElementById('scene').dataset.query")
    shiny = assert_same_as_cli(browser, root_folder, "browser-scene-shininess")
    assert shiny != plain


def test_a_dragged_light_draws_what_light_position_draws(browser, server, root_folder):
    open_viewer(browser, server)
    canvas = browser.find_element(By.ID, "scene")
    before = browser.execute_script(FRAMES)
    ActionChains(browser).key_down(Keys.ALT).move_to_element(canvas).click_and_hold() \
        .move_by_offset(60, 0).move_by_offset(0, -30).release().key_up(Keys.ALT).perform()
    next_frame(browser, before)
    # The last frame, drawn once the mouse is up, with the scene's samples.
    wait_for(browser, "return !document.getElementById('scene').dataset.query.includes('compression')")
    query = browser.execute_script("return document.getElementById('scene').dataset.query")
    assert "light=0" in query and "light-position=" in query
    assert_same_as_cli(browser, root_folder, "browser-scene-light")


def test_a_drag_orbits_as_orbit_does(browser, server, root_folder):
    open_viewer(browser, server)
    canvas = browser.find_element(By.ID, "scene")
    before = browser.execute_script(FRAMES)
    ActionChains(browser).move_to_element(canvas).click_and_hold().move_by_offset(40, 0) \
        .move_by_offset(40, 25).release().perform()
    next_frame(browser, before)
    wait_for(browser, "return !document.getElementById('scene').dataset.query.includes('compression')")
    query = dict(parse_qsl(browser.execute_script("return document.getElementById('scene').dataset.query")))
    assert float(query["yaw"]) != 0 and float(query["pitch"]) != 0, query
    assert_same_as_cli(browser, root_folder, "browser-scene-orbit")


def test_a_scene_file_opened_from_the_computer_is_drawn(browser, server, root_folder):
    open_viewer(browser, server)
    # A scene outside the root, as a file on the student's computer.
    folder = tempfile.mkdtemp(prefix="glint-browser-upload-")
    scene = os.path.join(folder, "two-spheres.json")
    with open(scene, "w") as f:
        json.dump({"image": {"width": 320, "height": 240, "background": [0.1, 0.1, 0.2]},
                   "camera": {"eye": [0, 0, 6], "center": [0, 0, 0]},
                   "lights": [{"position": [1, 1, 1, 0]}],
                   "materials": {"red": {"diffuse": [0.9, 0.3, 0.2, 1]}},
                   "objects": [{"type": "sphere", "radius": 1, "slices": 24, "stacks": 16,
                                "transform": [{"translate": [-1.2, 0, 0]}]},
                               {"type": "sphere", "radius": 0.7, "slices": 24, "stacks": 16, "material": "red",
                                "transform": [{"translate": [1.3, 0.3, 0]}]}]}, f)
    before = browser.execute_script(FRAMES)
    browser.find_element(By.ID, "upload").send_keys(scene)
    next_frame(browser, before)
    assert browser.execute_script("return document.getElementById('scene-file').value") == ""
    assert browser.execute_script("return document.getElementById('text').value") == open(scene).read()
    shutil.copy(scene, root_folder)
    assert_same_as_cli(browser, root_folder, "browser-scene-upload", "two-spheres.json")


def test_clicking_a_pixel_explains_it_with_the_commands_numbers(browser, server, root_folder):
    open_viewer(browser, server)
    change(browser, "const s = document.getElementById('shading'); s.value = 'phong';"
                    "s.dispatchEvent(new Event('change'))")
    canvas = browser.find_element(By.ID, "scene")
    size = canvas.size
    # The Phong sphere, at (496, 230) of the 640 x 480 picture: three lights' terms, light 1's highlight.
    ActionChains(browser).move_to_element_with_offset(canvas, 496 - size["width"] // 2,
                                                      230 - size["height"] // 2).click().perform()
    wait_for(browser, "return Number(document.getElementById('explain').dataset.done) >= 1")
    shown = json.loads(browser.execute_script("return document.getElementById('explain').dataset.json"))
    command = json.loads(browser.execute_script("return document.getElementById('explain').dataset.command"))
    assert command[:4] == ["glint", "explain", "showcase.json", "--pixel"]
    # Where the click lands, within a pixel (Selenium rounds the element's centre).
    x, y = map(int, command[4].split(","))
    assert abs(x - 496) <= 1 and abs(y - 230) <= 1 and shown["pixel"] == [x, y]
    run = subprocess.run([CLI, "explain", os.path.join(root_folder, "showcase.json"), *command[3:], "--json"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert shown == json.loads(run.stdout)
    # The panel's text is the command's, line for line.
    printed = subprocess.run([CLI, "explain", os.path.join(root_folder, "showcase.json"), *command[3:]],
                             capture_output=True, text=True, timeout=120)
    assert printed.returncode == 0, printed.stderr
    panel = browser.execute_script("return document.getElementById('explain-text').textContent")
    assert "at the pixel:" in panel and "light 2: L (" in panel
    assert panel.split("\n") == printed.stdout.rstrip("\n").split("\n")
    browser.save_screenshot(os.path.join(OUTPUT, "serve-scene-explain.png"))
