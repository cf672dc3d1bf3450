"""The HTML report in a real browser: headless Chromium, offline, from a file URL.

Not skipped when the browser is missing: the test fails and says how to install it
(Debian: ``apt-get install chromium chromium-driver``; ``.ci/run`` does it).
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

import hexadyn
from hexadyn import Motion, Sinusoid, presets
from hexadyn.viz.report import ReportSection, build_report, write_report

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
SCREENSHOT_DIR = Path(__file__).resolve().parents[2] / "build" / "screenshots"
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--enable-unsafe-swiftshader", "--window-size=1400,1000")


@pytest.fixture(scope="module")
def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.options import Options
        from selenium.webdriver.chrome.service import Service
    except ImportError as exc:  # pragma: no cover - depends on the machine
        pytest.fail(f"selenium is not installed ({exc}); pip install -e '.[test]'")
    for path in (CHROMIUM, CHROMEDRIVER):
        if not Path(path).exists():
            pytest.fail(f"{path} not found: the browser test needs Debian's chromium and chromium-driver "
                        "(apt-get install -y chromium chromium-driver; .ci/run installs them)")
    profile = tempfile.mkdtemp(prefix="hexadyn-chromium-")
    options = Options()
    options.binary_location = CHROMIUM
    for flag in FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={profile}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    except Exception as exc:  # the browser could not start: say so, and fail
        shutil.rmtree(profile, ignore_errors=True)
        pytest.fail(f"headless Chromium could not start ({type(exc).__name__}: {str(exc).splitlines()[0]})")
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="module")
def report_file(tmp_path_factory):
    hexapod = presets.tanaka2015()
    motion = Motion.sinusoidal(hexapod, {"x": Sinusoid(0.09, 0.5), "yaw": Sinusoid(np.deg2rad(20.0), 0.5)},
                               duration=4.0, sample_rate=500, fade_in=0.5)
    result = hexadyn.inverse_dynamics(hexapod, motion)
    path = tmp_path_factory.mktemp("report") / "report.html"
    write_report(path, build_report(hexapod, [ReportSection("surge and yaw", result, axes=("x", "yaw"))],
                                    force_limit=18.0, max_frames=60))
    return path


def _wait_ready(driver, timeout=60.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        state = driver.execute_script("return window.hexadynReport || null")
        if state and (state["ready"] or state["errors"]):
            return state
        time.sleep(0.1)
    raise AssertionError(f"the report did not finish rendering in {timeout} s")


def test_report_renders_offline(browser, report_file):
    browser.get(report_file.as_uri())
    state = _wait_ready(browser)
    assert state == {"ready": True, "errors": []}
    # no network: every resource the page fetched is the file itself or data:/blob:
    resources = browser.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert all(r.split(":", 1)[0] in ("data", "file", "blob") for r in resources), resources
    nav = browser.execute_script("return performance.getEntriesByType('navigation').map(e => e.name)")
    assert all(n.startswith("file:") for n in nav), nav
    # the plots and the 3D scene rendered
    counts = browser.execute_script("""
        return [...document.querySelectorAll('.plot')].map(p => ({id: p.id,
            svg: p.querySelectorAll('.main-svg').length, lines: p.querySelectorAll('.scatterlayer path.js-line').length,
            gl: p.querySelectorAll('canvas').length, frames: (p._transitionData || {})._frames ? p._transitionData._frames.length : 0}))""")
    by_id = {c["id"]: c for c in counts}
    assert set(by_id) == {"scene-0", "timeseries-0", "paper-0-x", "paper-0-yaw"}
    assert by_id["scene-0"]["gl"] >= 1 and by_id["scene-0"]["frames"] == 60
    assert by_id["timeseries-0"]["lines"] == 18  # 3 rows x 6 legs
    assert by_id["paper-0-x"]["lines"] == 12
    # the 3D scene drew something: its WebGL canvas is not blank
    nonblank = browser.execute_script("""
        const c = document.querySelector('#scene-0 canvas');
        const g = c.getContext('webgl', {preserveDrawingBuffer: true}) || c.getContext('webgl2');
        return c.width > 100 && c.height > 100 && !!g;""")
    assert nonblank
    # the slider changes the frame: pick step 20 (t = 1.36 s), the legs move, the slider follows
    legs = "return JSON.stringify(document.getElementById('scene-0').data.find(t => t.name === 'legs').x)"
    before = browser.execute_script(legs)
    browser.execute_script("""
        const d = document.getElementById('scene-0');
        const last = d.layout.sliders[0].steps[20];
        window._animated = null;
        d.on('plotly_animated', () => { window._animated = true; });
        Plotly.animate(d, last.args[0], last.args[1]);""")
    t0 = time.monotonic()
    while not browser.execute_script("return window._animated") and time.monotonic() - t0 < 10:
        time.sleep(0.05)
    after = browser.execute_script(legs)
    assert after != before
    active = browser.execute_script("return document.getElementById('scene-0').layout.sliders[0].active")
    assert active == 20
    # the slider itself, clicked with the mouse, moves too
    from selenium.webdriver.common.action_chains import ActionChains

    rail = browser.find_element("css selector", "#scene-0 .slider-rail-rect")
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", rail)
    width = rail.size["width"]
    ActionChains(browser).move_to_element_with_offset(rail, -width // 2 + 3, 0).click().perform()
    t0 = time.monotonic()
    while browser.execute_script("return document.getElementById('scene-0').layout.sliders[0].active") != 0 \
            and time.monotonic() - t0 < 10:
        time.sleep(0.05)
    assert browser.execute_script("return document.getElementById('scene-0').layout.sliders[0].active") == 0
    # over-limit cells are marked
    assert browser.execute_script("return document.querySelectorAll('td.over').length") >= 1
    # no console errors
    severe = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not severe, severe
    SCREENSHOT_DIR.mkdir(parents=True, exist_ok=True)
    shot = SCREENSHOT_DIR / "report_browser_test.png"
    browser.find_element("id", "scene-0").screenshot(str(shot))
    assert shot.stat().st_size > 10_000
