"""The explorer page in headless Chromium: what it draws is, byte for byte,
what `glint mandelbrot` writes for the same view, after a wheel zoom, a
click at a pixel, a drag, a box zoom and the keys too; errors show the command's message; deep zooms are
shown from their decimal strings."""

import base64
import os
from decimal import Decimal, getcontext
from urllib.parse import parse_qsl

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

from conftest import OUTPUT, cli_message, cli_picture, decode_png, wait_for

getcontext().prec = 80


def open_page(browser, server, query=""):
    browser.get(server + query)
    return wait_for(browser, "return document.body.dataset.state === 'ready' && "
                             "Number(document.getElementById('picture').dataset.pictures)")


def next_picture(browser, count):
    return wait_for(browser, "return document.body.dataset.state === 'ready' && "
                             f"Number(document.getElementById('picture').dataset.pictures) > {count} && "
                             "Number(document.getElementById('picture').dataset.pictures)")


def canvas_pixels(browser):
    url = browser.execute_script("return document.getElementById('picture').toDataURL('image/png')")
    return decode_png(base64.b64decode(url.split(",", 1)[1]))


def shown_query(browser):
    return parse_qsl(browser.execute_script("return document.getElementById('picture').dataset.query"),
                     keep_blank_values=True)


def assert_same_as_cli(browser, name):
    query = shown_query(browser)
    command = browser.execute_script("return window.glintExplorer.state.set")
    width, height, page = canvas_pixels(browser)
    cli_width, cli_height, cli = cli_picture(command, query, name)
    assert (width, height) == (cli_width, cli_height)
    if page != cli:
        differing = sum(1 for i in range(0, len(cli), 3) if page[i:i + 3] != cli[i:i + 3])
        raise AssertionError(f"{differing} of {width * height} pixels differ from glint {command} for {query}")
    return dict(query)


def canvas_size(browser):
    return browser.execute_script("const c = document.getElementById('picture'); return [c.width, c.height]")


def point_at(view, x, y, width, height):
    """The complex point at canvas pixel position (x, y) of a view (Decimal)."""
    scale = Decimal(4) / (Decimal(view["zoom"]) * height)
    return (Decimal(view["re"]) + (Decimal(x) - Decimal(width) / 2) * scale,
            Decimal(view["im"]) + (Decimal(height) / 2 - Decimal(y)) * scale)


def test_page_draws_the_commands_picture(browser, server):
    open_page(browser, server)
    view = assert_same_as_cli(browser, "browser-initial")
    assert view["re"] == "-0.75" and view["zoom"] == "1" and view["iterations"] == "256"
    browser.save_screenshot(os.path.join(OUTPUT, "serve-mandelbrot.png"))


def test_wheel_zoom_at_a_pixel_matches_the_command(browser, server):
    count = open_page(browser, server, "?re=-0.75&im=0.1&zoom=2")
    width, height = canvas_size(browser)
    before = dict(shown_query(browser))
    canvas = browser.find_element(By.ID, "picture")
    # 150 px right of and 60 px above the canvas's centre.
    ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(canvas, 150, -60), 0, -100).perform()
    next_picture(browser, count)
    after = assert_same_as_cli(browser, "browser-wheel")
    assert Decimal(after["zoom"]) == Decimal(before["zoom"]) * 2
    # The point under the cursor stays under it (to a hundredth of a pixel).
    x, y = (float(v) for v in browser.execute_script("return document.getElementById('picture').dataset.cursor").split(","))
    assert abs(x - (width / 2 + 150)) <= 1 and abs(y - (height / 2 - 60)) <= 1
    re0, im0 = point_at(before, x, y, width, height)
    re1, im1 = point_at(after, x, y, width, height)
    pixel = Decimal(4) / (Decimal(after["zoom"]) * height)
    assert abs(re1 - re0) < pixel / 100 and abs(im1 - im0) < pixel / 100


def test_click_zoom_at_a_pixel_matches_the_command(browser, server):
    count = open_page(browser, server, "?re=-0.1&im=0.85&zoom=8&iterations=400")
    canvas = browser.find_element(By.ID, "picture")
    ActionChains(browser).move_to_element_with_offset(canvas, -80, 40).click().perform()
    next_picture(browser, count)
    after = assert_same_as_cli(browser, "browser-click")
    assert Decimal(after["zoom"]) == 16 and after["iterations"] == "400"


def assert_centre_at(view, point, height):
    """The view's centre is `point` (Decimal re, im) to a hundredth of its pixel."""
    pixel = Decimal(4) / (Decimal(view["zoom"]) * height)
    assert abs(Decimal(view["re"]) - point[0]) < pixel / 100, (view, point)
    assert abs(Decimal(view["im"]) - point[1]) < pixel / 100, (view, point)


def test_drag_pan_box_zoom_and_keys_match_the_command(browser, server):
    count = open_page(browser, server, "?re=-0.75&im=0.1&zoom=2&iterations=300")
    width, height = canvas_size(browser)
    canvas = browser.find_element(By.ID, "picture")
    cursor = "return document.getElementById('picture').dataset.cursor"

    def pointer():
        return tuple(float(v) for v in browser.execute_script(cursor).split(","))

    # A drag moves the picture with the mouse: the point under the pointer
    # where the drag began is under it where it ends.
    before = dict(shown_query(browser))
    actions = ActionChains(browser).move_to_element_with_offset(canvas, -40, 20)
    actions.perform()
    start = pointer()
    ActionChains(browser).click_and_hold().move_by_offset(60, 0).move_by_offset(60, -50).release().perform()
    count = next_picture(browser, count)
    end = pointer()
    panned = assert_same_as_cli(browser, "browser-pan")
    assert panned["zoom"] == before["zoom"]
    grabbed = point_at(before, *start, width, height)
    under = point_at(panned, *end, width, height)
    pixel = Decimal(4) / (Decimal(panned["zoom"]) * height)
    assert abs(grabbed[0] - under[0]) < pixel / 100 and abs(grabbed[1] - under[1]) < pixel / 100, (start, end)

    # Shift-drag: the box's centre becomes the view's, and the box fills it.
    before = panned
    ActionChains(browser).move_to_element_with_offset(canvas, -90, -60).perform()
    corner = pointer()
    ActionChains(browser).key_down(Keys.SHIFT).click_and_hold().move_by_offset(90, 60).move_by_offset(90, 60) \
        .release().key_up(Keys.SHIFT).perform()
    count = next_picture(browser, count)
    opposite = pointer()
    boxed = assert_same_as_cli(browser, "browser-box")
    box_width, box_height = abs(opposite[0] - corner[0]), abs(opposite[1] - corner[1])
    factor = Decimal(min(width / box_width, height / box_height))
    # The page keeps a zoom to 6 significant digits (decimal.js, scaleZoom).
    assert abs(Decimal(boxed["zoom"]) / Decimal(before["zoom"]) - factor) < factor * Decimal("1e-5"), boxed
    assert_centre_at(boxed, point_at(before, (corner[0] + opposite[0]) / 2, (corner[1] + opposite[1]) / 2,
                                     width, height), height)

    # "+" zooms by 2 at the centre; the right arrow pans by an eighth of the height.
    before = boxed
    browser.find_element(By.TAG_NAME, "body").send_keys("+")
    count = next_picture(browser, count)
    zoomed = assert_same_as_cli(browser, "browser-key-zoom")
    assert abs(Decimal(zoomed["zoom"]) / Decimal(before["zoom"]) - 2) < Decimal("2e-5"), zoomed
    assert_centre_at(zoomed, (Decimal(before["re"]), Decimal(before["im"])), height)
    browser.find_element(By.TAG_NAME, "body").send_keys(Keys.ARROW_RIGHT)
    next_picture(browser, count)
    moved = assert_same_as_cli(browser, "browser-key-pan")
    assert_centre_at(moved, point_at(zoomed, width / 2 + height / 8, height / 2, width, height), height)


def test_tiles_arrive_before_the_picture_which_is_the_commands(browser, server):
    # A perturbation view (pixel spacing below 1e-10) of 3000 iterations:
    # it renders long enough for tiles to come before the picture.
    open_page(browser, server, "?re=-0.7436438870371587&im=0.1318259042053119&zoom=1e12&iterations=3000")
    timings = browser.execute_script("return {...window.glintExplorer.timings}")
    assert timings["tiles"] > 0, f"no tile was drawn before the picture: {timings}"
    assert timings["preview"] <= timings["firstTile"] <= timings["picture"], timings
    assert browser.execute_script("return document.getElementById('picture').dataset.tiles") == str(timings["tiles"])
    # The tiles, coloured with the preview's range, are replaced by the command's picture.
    assert_same_as_cli(browser, "browser-tiles")


def test_bad_value_shows_the_commands_message(browser, server):
    open_page(browser, server)
    field = browser.find_element(By.ID, "iterations")
    field.clear()
    field.send_keys("abc\n")
    browser.execute_script("document.getElementById('iterations').dispatchEvent(new Event('change'))")
    shown = wait_for(browser, "return document.body.dataset.state === 'error' && "
                              "document.getElementById('message').textContent")
    assert shown == cli_message(["mandelbrot", "--iterations", "abc"])


def test_deep_zoom_is_shown_from_its_decimal_string(browser, server):
    browser.get(server + "?re=-1.75&im=0&zoom=1e1086&iterations=100")
    wait_for(browser, "return document.getElementById('zoom-shown').textContent === '1e1086'", 30)
    browser.execute_script("window.glintExplorer.zoomAt(10, 10, 2)")
    shown = wait_for(browser, "return document.getElementById('zoom-shown').textContent", 10)
    assert shown == "2e1086"
    address = dict(parse_qsl(browser.execute_script("return location.search.slice(1)")))
    assert address["zoom"] == "2e1086"
    # The centre moved by a fraction of a pixel at 1e1086: 1100 digits after the point.
    assert len(address["re"].split(".")[1]) > 1086


def test_location_file_under_the_root_is_opened(browser, server):
    count = open_page(browser, server)
    wait_for(browser, "return document.getElementById('root-files').options.length > 1", 30)
    browser.execute_script("const s = document.getElementById('root-files'); s.value = 'seahorse.kfr';"
                           "s.dispatchEvent(new Event('change'))")
    next_picture(browser, count)
    view = assert_same_as_cli(browser, "browser-location")
    assert view["re"] == "-0.7436438870371587" and view["zoom"] == "2E5" and view["iterations"] == "1200"


def test_view_in_the_address_is_restored(browser, server):
    open_page(browser, server, "?set=julia&c=-0.8,0.156&re=0.1&im=-0.2&zoom=3&palette=ocean&coloring=smooth")
    view = assert_same_as_cli(browser, "browser-julia")
    assert view["c"] == "-0.8,0.156" and view["palette"] == "ocean" and view["smooth"] == "1"


def test_scene_viewer_switches_shading_and_shows_errors_at_their_place(browser, server):
    browser.get(server + "scene.html?scene=showcase.json")
    wait_for(browser, "return Number(document.getElementById('scene').dataset.frames) >= 1")
    first = browser.execute_script("return document.getElementById('scene').toDataURL('image/png')")
    frames = browser.execute_script("return Number(document.getElementById('scene').dataset.frames)")
    browser.execute_script("const s = document.getElementById('shading'); s.value = 'flat';"
                           "s.dispatchEvent(new Event('change'))")
    wait_for(browser, f"return Number(document.getElementById('scene').dataset.frames) > {frames}")
    flat = browser.execute_script("return document.getElementById('scene').toDataURL('image/png')")
    assert flat != first
    browser.execute_script("const t = document.getElementById('text'); t.value = '{\"objects\": [\\n  }';"
                           "t.dispatchEvent(new Event('input'))")
    shown = wait_for(browser, "return document.body.dataset.state === 'error' && "
                              "document.getElementById('message').textContent")
    assert shown.startswith("scene.json:2:3: JSON syntax error")
    assert browser.execute_script("return document.getElementById('text').selectionStart") == len('{"objects": [\n  ')
    browser.save_screenshot(os.path.join(OUTPUT, "serve-scene.png"))
