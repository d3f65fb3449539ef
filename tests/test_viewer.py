"""The interactive viewer (``cpgwalk view``, ``cpgwalk simulate --view``): the page's data, its bad inputs, and a
real headless browser (Debian's chromium through selenium; skipped when either is missing)."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import viewer
from cpgwalk.cli import main
from cpgwalk.render import landmarks
from cpgwalk.sim.trajectory import Trajectory

REPO = Path(__file__).resolve().parents[1]
SCREENSHOT = REPO / "docs" / "viewer.png"
PUSH = ["--set", "scenario.push.force_N=80", "--set", "scenario.push.start_s=2.0",
        "--set", "scenario.push.duration_s=0.1", "--set", "scenario.ground.slope_deg=3",
        "--set", "scenario.ground.slope_start_m=2.0"]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A 4 s tuned walk with a push and an upslope, written by ``cpgwalk simulate --view``."""
    out = tmp_path_factory.mktemp("view") / "run"
    assert main(["simulate", "tuned", "--seconds", "4", "--out", str(out), "--quiet", "--no-plots", "--view",
                 *PUSH]) == 0
    return out


def page_data(html: str) -> dict:
    m = re.search(r'<script type="application/json" id="cpgwalk-data">(.*?)</script>', html, re.S)
    assert m, "no data block"
    return json.loads(m.group(1))


# ------------------------------------------------------------------------------------------ contents
def test_simulate_view_writes_the_page_beside_the_outputs(run_dir):
    html = (run_dir / "viewer.html").read_text()
    s = json.loads((run_dir / "summary.json").read_text())
    assert s["viewer"] == "viewer.html"
    assert not [p.name for p in run_dir.iterdir() if p.name.startswith(".") or p.name.endswith(".tmp")]
    d = page_data(html)
    assert d["title"]["config"] == "tuned" and d["title"]["status"] == "walking"
    assert d["push"] == {"force_N": 80.0, "start_s": 2.0, "duration_s": 0.1}
    assert d["ground"]["slope_deg"] == 3.0 and d["ground"]["slope_start_m"] == 2.0


def test_the_page_is_self_contained(run_dir):
    html = (run_dir / "viewer.html").read_text()
    # nothing is fetched: no external script, style, image or font; the only URL is the SVG namespace
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", html))
    assert urls == {"http://www.w3.org/2000/svg"}, urls
    assert not re.search(r"<script[^>]+src=|<link[^>]+stylesheet|@import|url\(http", html)
    assert "{{" not in html  # every placeholder filled


def test_frames_use_the_simulators_kinematics(run_dir):
    """The stick points are render.landmarks (the compiled link frames) at the kept samples, in mm."""
    run = viewer.load_run(run_dir)
    d = viewer.view_data(run)
    idx = viewer.frame_indices(run.traj.t)
    n = len(idx)
    assert d["t"] == pytest.approx(run.traj.t[idx].tolist(), abs=1e-5)
    assert n == 401 and d["decimation"]["frame_dt_s"] == pytest.approx(0.01)  # 4 s at 100 Hz, last included
    stick = np.array(d["stick"]).reshape(n, d["n_stick"], 2) / 1000.0
    for k in (0, n // 3, n - 1):
        lm = landmarks(run.traj.q[idx[k]], run.P)
        assert stick[k, 0] == pytest.approx(lm[0, 0], abs=6e-4)    # hip
        assert stick[k, 6] == pytest.approx(lm[0, 6], abs=6e-4)    # right toe
        assert stick[k, 10] == pytest.approx(lm[1, 6], abs=6e-4)   # left toe
    hip_r = np.array(d["joints"]["hip_r"]) / 1000.0
    assert hip_r == pytest.approx(run.traj.joint("hip", 0)[idx], abs=6e-4)
    assert len(d["act"]) == 18 * n and 0 <= min(d["act"]) and max(d["act"]) <= 1000
    # the ground follows the slope: flat to x = 2 m, then tan(3 deg)
    gx, gy = np.array(d["ground"]["x"]), np.array(d["ground"]["y"])
    assert np.interp(1.9, gx, gy) == 0.0
    assert np.interp(3.0, gx, gy) == pytest.approx(math.tan(math.radians(3.0)), rel=1e-3)


def test_events_reference_cycles_and_footprints(run_dir):
    run = viewer.load_run(run_dir)
    d = viewer.view_data(run)
    kinds = {e["kind"] for e in d["events"]}
    assert {"contact", "off"} <= kinds
    assert len(d["events"]) == len(run.traj.events)
    assert all("x" in e for e in d["events"] if e["kind"] in ("contact", "off"))
    cyc = d["ref"]["cycles"]
    assert len(cyc) >= 3                                   # complete cycles plus the first and last
    assert all(b > a for a, b in cyc)
    assert cyc[0][0] < 0.2 and cyc[-1][1] >= run.traj.t[-1] - 0.2
    assert len(d["ref"]["hip"]) == 101


def test_frame_indices_decimate_long_runs():
    t = np.arange(0, 60.0 + 1e-9, 1e-3)
    idx = viewer.frame_indices(t)
    assert idx[0] == 0 and idx[-1] == len(t) - 1 and len(idx) <= viewer.MAX_FRAMES
    assert np.all(np.diff(idx) > 0)
    idx = viewer.frame_indices(t[:10001])        # 10 s: the rate limit (100 Hz) decides
    assert len(idx) == 1001
    assert len(viewer.frame_indices(t[:5], max_rate_hz=1e9)) == 5
    assert list(viewer.frame_indices(t[:1])) == [0]


def test_long_run_page_size(tmp_path, run_dir):
    """A 60 s run (made by tiling the 4 s run) stays a few MB at most."""
    run = viewer.load_run(run_dir)
    tr = run.traj
    k = 15
    n = len(tr.t)
    dt = float(tr.t[1] - tr.t[0])
    tiled = Trajectory(**{f: np.concatenate([getattr(tr, f)] * k) for f in
                          ("q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com")},
                       t=np.arange(n * k) * dt, events=tr.events, status="walking", end_time=n * k * dt)
    run.traj = tiled
    path = viewer.write_view(run, tmp_path / "long.html")
    d = page_data(path.read_text())
    assert len(d["t"]) <= viewer.MAX_FRAMES
    assert path.stat().st_size < 3_000_000


def test_data_cannot_close_the_script(run_dir, tmp_path):
    run = viewer.load_run(run_dir)
    run.source = "</script><script>alert(1)</script>"
    html = viewer.render_html(viewer.view_data(run))
    assert "<script>alert(1)" not in html
    assert page_data(html)["source"] == run.source


# ------------------------------------------------------------------------------------------ bad input
def _bad(tmp_path, capsys, argv, *needles):
    before = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*"))
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    for n in needles:
        assert n in err, (n, err)
    after = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*"))
    assert after == before  # nothing written


def test_missing_folder(tmp_path, capsys):
    _bad(tmp_path, capsys, ["view", str(tmp_path / "nope")], "run folder not found", "nope")


def test_not_a_run_folder(tmp_path, capsys):
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "notes.txt").write_text("x")
    _bad(tmp_path, capsys, ["view", str(tmp_path / "d")], "not a run folder", "trajectory.npz")
    (tmp_path / "f.txt").write_text("x")
    _bad(tmp_path, capsys, ["view", str(tmp_path / "f.txt")], "is not a folder")


def test_corrupt_files(tmp_path, capsys, run_dir):
    d = tmp_path / "run"
    shutil.copytree(run_dir, d)
    (d / "viewer.html").unlink()
    good = (d / "trajectory.npz").read_bytes()
    (d / "trajectory.npz").write_bytes(good[: len(good) // 2])
    _bad(tmp_path, capsys, ["view", str(d)], "trajectory.npz", "cannot be read")
    (d / "trajectory.npz").write_bytes(b"not a zip at all")
    _bad(tmp_path, capsys, ["view", str(d)], "trajectory.npz", "cannot be read")
    np.savez(d / "trajectory.npz", t=np.zeros(3))
    _bad(tmp_path, capsys, ["view", str(d)], "trajectory.npz")
    (d / "trajectory.npz").write_bytes(good)
    (d / "summary.json").write_text("{not json")
    _bad(tmp_path, capsys, ["view", str(d)], "summary.json", "cannot be read")
    (d / "summary.json").unlink()
    (d / "config.resolved.yaml").write_text("name: x\nnervous: {K_phi: -1}\n")
    _bad(tmp_path, capsys, ["view", str(d)], "config.resolved.yaml")


def test_bad_options(tmp_path, capsys, run_dir):
    d = tmp_path / "run"
    shutil.copytree(run_dir, d)
    (d / "viewer.html").unlink()
    _bad(tmp_path, capsys, ["view", str(d), "--out", str(tmp_path)], "is a folder")
    _bad(tmp_path, capsys, ["view", str(d), "--max-frames", "1"], "--max-frames")
    _bad(tmp_path, capsys, ["view", str(d), "--max-rate", "0"], "--max-rate")


def test_view_command_writes_the_page(tmp_path, capsys, run_dir):
    d = tmp_path / "run"
    shutil.copytree(run_dir, d)
    (d / "summary.json").unlink()  # optional
    out = tmp_path / "sub" / "page.html"
    assert main(["view", str(d), "--out", str(out), "--max-frames", "50"]) == 0
    assert "wrote" in capsys.readouterr().out
    data = page_data(out.read_text())
    assert len(data["t"]) <= 50 and data["title"]["config"] == "tuned"
    assert not [p for p in out.parent.iterdir() if p.name != "page.html"]


# ------------------------------------------------------------------------------------------ browser
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")


@pytest.fixture(scope="module")
def browser():
    if not (CHROMIUM and CHROMEDRIVER):
        pytest.skip("needs Debian's chromium and chromium-driver (apt-get install chromium chromium-driver); "
                    "not installed")
    webdriver = pytest.importorskip("selenium.webdriver", reason="needs selenium (pip install -e \".[browser]\")")
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="cpgwalk-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--disable-dev-shm-usage", "--hide-scrollbars", f"--user-data-dir={profile}", "--window-size=1400,900"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    try:
        yield drv
    finally:
        drv.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _wait(fn, timeout=5.0):
    t_end = time.monotonic() + timeout
    while True:
        v = fn()
        if v or time.monotonic() > t_end:
            return v
        time.sleep(0.05)


@pytest.mark.browser
def test_in_a_headless_browser(browser, run_dir):
    """Loads without console errors, plays, scrubs (the cursor follows) and leaves a screenshot in docs/."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    drv = browser
    drv.get((run_dir / "viewer.html").resolve().as_uri())
    assert _wait(lambda: drv.execute_script("return !!window.cpgwalkViewer"))
    errors = [e for e in drv.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []
    n = drv.execute_script("return window.cpgwalkViewer.frames")
    assert n == 401
    frame_text = drv.find_element(By.ID, "frame-text")
    time_text = drv.find_element(By.ID, "time-text")
    assert frame_text.text == f"frame 1 / {n}"
    panels = drv.find_elements(By.CSS_SELECTOR, "svg.panel")
    assert {p.get_attribute("data-name") for p in panels} == {"hip", "knee", "ankle", "grf", "pitch", "events", "act"}
    cursor = drv.find_element(By.CSS_SELECTOR, 'svg.panel[data-name="hip"] line.cursor')
    x_start = float(cursor.get_attribute("x1"))

    # play: the animation advances by itself
    t_before = time_text.text
    drv.find_element(By.ID, "play").click()
    assert _wait(lambda: drv.execute_script("return window.cpgwalkViewer.frame()") > 10, 5.0)
    drv.find_element(By.ID, "play").click()  # pause
    assert drv.execute_script("return window.cpgwalkViewer.playing()") is False
    assert time_text.text != t_before and frame_text.text != f"frame 1 / {n}"

    # scrub with the keyboard on the slider, as a person would: the frame and every cursor follow
    slider = drv.find_element(By.ID, "scrub")
    slider.send_keys(Keys.END)
    assert _wait(lambda: frame_text.text == f"frame {n} / {n}")
    x_end = float(cursor.get_attribute("x1"))
    assert x_end > x_start + 200
    slider.send_keys(Keys.HOME)
    assert _wait(lambda: frame_text.text == f"frame 1 / {n}")
    assert float(cursor.get_attribute("x1")) == pytest.approx(x_start, abs=0.5)
    # a click on a trace seeks there: the middle of the hip panel is about half the run
    drv.execute_script("arguments[0].scrollIntoView()", panels[0])
    w = panels[0].size["width"]
    from selenium.webdriver import ActionChains

    ActionChains(drv).move_to_element_with_offset(panels[0], int(w * 0.02), 0).click().perform()
    t_click = drv.execute_script("return window.cpgwalkViewer.time()")
    assert 1.6 < t_click < 2.4, t_click
    # the push arrow shows during the push only
    drv.execute_script("window.cpgwalkViewer.seek(2.05)")
    assert drv.execute_script("return [...document.querySelectorAll('#stage text')].some("
                              "t => t.textContent === 'push 80 N' && t.closest('g').getAttribute('display') "
                              "!== 'none')")
    assert [e for e in drv.get_log("browser") if e["level"] in ("SEVERE", "ERROR")] == []

    # screenshot for the README: the whole page, at the push
    h = drv.execute_script("return document.documentElement.scrollHeight")
    drv.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                        {"width": 1400, "height": int(h), "deviceScaleFactor": 1, "mobile": False})
    drv.execute_script("window.scrollTo(0, 0)")
    time.sleep(0.3)  # the panels are rebuilt after the resize
    png = drv.get_screenshot_as_png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000
    if os.environ.get("CPGWALK_UPDATE_SCREENSHOT") == "1":  # a test run leaves the docs alone unless asked
        from cpgwalk.io import atomic_write_bytes

        atomic_write_bytes(SCREENSHOT, png)
