"""The fractal workbench and the colour page in headless Chromium: dragging a
generator point changes the dimension shown to the library's value for the
new generator (as `glint curve` prints it), and the colour page's fields stay
in sync with glint's own conversions (as `glint color --all` prints them)."""

import os
import subprocess

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

from conftest import CLI, OUTPUT, wait_for


def curve_summary(generator, depth):
    run = subprocess.run([CLI, "curve", "koch", "--generator", generator, "--depth", str(depth)],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    lines = dict(line.split(": ", 1) for line in run.stdout.splitlines() if ": " in line)
    return lines["segments"], lines["similarity dimension"].split(" (")[0]


def shown(browser, element_id):
    return browser.find_element(By.ID, element_id).text


def wait_curve(browser):
    wait_for(browser, "return document.body.dataset.curve === 'ready' && "
                      "document.getElementById('segments').textContent !== ''")


def test_dragging_a_generator_point_shows_the_librarys_dimension(browser, server):
    browser.get(server + "fractal.html")
    wait_curve(browser)
    generator = browser.find_element(By.ID, "generator-text").get_attribute("value")
    segments, dimension = curve_summary(generator, 4)
    assert shown(browser, "segments") == segments == "256"
    assert shown(browser, "similarity") == dimension
    before = dimension

    # Drag the Koch generator's peak (its third point) up by 40 pixels.
    editor = browser.find_element(By.ID, "generator")
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", editor)
    peak = browser.execute_script(
        "const e = document.getElementById('generator'); const s = e.width / 1.2;"
        "return [(0.5 + 0.1) * s - e.width / 2, e.height / 2 - 0.2887 * s - e.height / 2];")
    ActionChains(browser).move_to_element_with_offset(editor, round(peak[0]), round(peak[1])).click_and_hold() \
        .move_by_offset(0, -40).release().perform()
    wait_for(browser, "return document.body.dataset.curve === 'ready' && "
                      f"document.getElementById('similarity').textContent !== '{before}'")
    wait_curve(browser)
    generator = browser.find_element(By.ID, "generator-text").get_attribute("value")
    assert generator.split()[2] != "0.5,0.2887", generator
    segments, dimension = curve_summary(generator, 4)
    assert shown(browser, "segments") == segments
    assert shown(browser, "similarity") == dimension != before
    assert shown(browser, "box-dimension") != ""

    # A point added, then the depth past the server's limit: its message.
    browser.find_element(By.ID, "add-point").click()
    wait_for(browser, "return document.getElementById('generator-text').value.split(' ').length === 6")
    wait_curve(browser)
    segments, dimension = curve_summary(browser.find_element(By.ID, "generator-text").get_attribute("value"), 4)
    assert shown(browser, "segments") == segments == "625"
    depth = browser.find_element(By.ID, "depth")
    depth.clear()
    depth.send_keys("9")
    browser.execute_script("document.getElementById('depth').dispatchEvent(new Event('change'))")
    wait_for(browser, "return document.getElementById('message').textContent !== ''")
    assert "over this server's limit of 131072" in shown(browser, "message")
    depth.clear()
    depth.send_keys("3")
    browser.execute_script("document.getElementById('depth').dispatchEvent(new Event('change'))")
    wait_for(browser, "return document.getElementById('message').textContent === '' && "
                      "document.getElementById('segments').textContent === '125'")
    wait_for(browser, "return document.body.dataset.terrain === 'ready' && document.body.dataset.planet === 'ready'")
    assert shown(browser, "terrain-measured").startswith("D = ")
    # The whole page (curve, generator, terrain and planet) in the screenshot.
    size = browser.get_window_size()
    browser.set_window_size(1100, 1330)
    browser.save_screenshot(os.path.join(OUTPUT, "serve-fractal.png"))
    browser.set_window_size(size["width"], size["height"])


def colour_all(value):
    run = subprocess.run([CLI, "color", value, "--all"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    return {line.split(":", 1)[0]: line.split(":", 1)[1] for line in run.stdout.splitlines()}


def fields(browser):
    return browser.execute_script(
        "const out = {};"
        "for (const row of document.querySelectorAll('tr[data-space]'))"
        "  out[row.dataset.space] = [...row.querySelectorAll('input:not([type=range])')].map(i => i.value).join(',');"
        "return out;")


def answers(browser):
    return int(browser.execute_script("return Number(document.body.dataset.answers || 0)"))


def type_into(browser, space, index, text):
    count = answers(browser)
    field = browser.find_elements(By.CSS_SELECTOR, f"tr[data-space='{space}'] input")[index]
    field.send_keys(Keys.CONTROL + "a")  # the field's text replaced
    field.send_keys(text)
    wait_for(browser, f"return document.body.dataset.state === 'ready' && "
                      f"Number(document.body.dataset.answers) > {count}")


def assert_in_sync(browser, value, edited):
    expected = colour_all(value)
    page = fields(browser)
    for space in ("rgb", "cmy", "cmyk", "hsv", "hsl", "hex"):
        if space != edited:
            assert page[space] == expected[space], (space, page[space], expected[space])


def test_colour_fields_stay_in_sync_with_the_librarys_conversions(browser, server):
    browser.get(server + "colour.html")
    wait_for(browser, "return document.body.dataset.state === 'ready' && Number(document.body.dataset.answers) >= 1")
    assert_in_sync(browser, "rgb:0.3,0.2,0.4", None)

    type_into(browser, "rgb", 0, "0.9")
    assert_in_sync(browser, "rgb:0.9,0.2,0.4", "rgb")
    type_into(browser, "hsv", 0, "120")
    assert_in_sync(browser, "hsv:" + fields(browser)["hsv"], "hsv")
    type_into(browser, "cmyk", 3, "0.5")
    assert_in_sync(browser, "cmyk:" + fields(browser)["cmyk"], "cmyk")
    type_into(browser, "hex", 0, "#ff8000")
    assert_in_sync(browser, "hex:#ff8000", "hex")
    assert browser.execute_script("return getComputedStyle(document.getElementById('swatch')).backgroundColor") \
        == "rgb(255, 128, 0)"

    # A wavelength typed in: every model shows what glint makes of it, and the
    # dominant wavelength of that colour is the one typed.
    type_into(browser, "wavelength", 0, "520")
    assert_in_sync(browser, "wavelength:520", "wavelength")
    type_into(browser, "rgb", 2, "0.3")
    shown_nm = fields(browser)["wavelength"]
    assert shown_nm != "" and 380 <= float(shown_nm) <= 780

    # A value out of range: the command's message.
    type_into(browser, "rgb", 1, "1.5")
    run = subprocess.run([CLI, "color", "rgb:" + fields(browser)["rgb"], "--all"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2
    assert shown(browser, "message") == run.stderr.strip().removeprefix("glint: ")
    type_into(browser, "rgb", 1, "0.6")
    assert shown(browser, "message") == ""
    browser.save_screenshot(os.path.join(OUTPUT, "serve-colour.png"))


def test_dragging_the_rgb_cube_turns_it_and_keeps_the_colour(browser, server):
    browser.get(server + "colour.html")
    wait_for(browser, "return document.body.dataset.state === 'ready' && Number(document.body.dataset.answers) >= 1")
    type_into(browser, "hex", 0, "#ff8000")
    before = fields(browser)
    cube = browser.find_element(By.ID, "cube")
    picture = "return document.getElementById('cube').toDataURL()"
    angles = "return [document.getElementById('cube').dataset.yaw, document.getElementById('cube').dataset.pitch]"
    first_picture, first_angles = browser.execute_script(picture), browser.execute_script(angles)
    ActionChains(browser).move_to_element_with_offset(cube, 20, 10).click_and_hold() \
        .move_by_offset(40, 0).move_by_offset(40, 25).release().perform()
    turned_angles = browser.execute_script(angles)
    assert turned_angles[0] != first_angles[0] and turned_angles[1] != first_angles[1], (first_angles, turned_angles)
    assert browser.execute_script(picture) != first_picture, "the drag left the cube as it was"
    # The colour is the same one: every field, and the swatch.
    assert fields(browser) == before
    assert_in_sync(browser, "hex:#ff8000", None)
    assert browser.execute_script("return getComputedStyle(document.getElementById('swatch')).backgroundColor") \
        == "rgb(255, 128, 0)"
    browser.save_screenshot(os.path.join(OUTPUT, "serve-colour-turned.png"))
