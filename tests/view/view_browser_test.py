#!/usr/bin/python3
"""The viewer page of a panda-shelf run in headless Chromium.

usage: view_browser_test.py LESPLAN WORK_DIR

Plans panda-shelf (seed 1, 6000 iterations: a solution), writes its page with `lesplan view`, and
in headless Chromium (software WebGL, SwiftShader):
  - the page reaches data-status="ready" and records no JavaScript error (its error box, which
    collects uncaught errors, rejected promises and console.error, stays empty; Chromium's log
    has no "Uncaught");
  - a screenshot at #t=0 has robot pixels (orange, hue 20-40 degrees) and obstacle pixels (blue,
    hue 205-230) and end-effector trace pixels (magenta, hue 285-315);
  - scrubbing to the end (#t=1) changes the picture: the robot's pixels move;
  - the tree is hidden at first (body data-tree="hidden") in the robot scene and in a 6-D
    potential-6d run (its path pixels, red, are on the screen), shown with #tree=1, and shown at
    first in a 2-D potential-2d run.
Exit status 77 (skipped, with a message) when Chromium is not installed.
"""
import os
import shutil
import subprocess
import sys

import numpy as np
from matplotlib import colors, image

SIZE = (1000, 700)


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def browser(exe, args, url, log):
    cmd = [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
           "--enable-unsafe-swiftshader", "--hide-scrollbars", "--no-first-run",
           f"--window-size={SIZE[0]},{SIZE[1]}", "--enable-logging=stderr", "--v=0"] + args + [url]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    with open(log, "a") as f:
        f.write(" ".join(cmd) + "\n" + r.stderr + "\n")
    if r.returncode != 0:
        sys.exit(f"FAIL: chromium exited with {r.returncode}: {r.stderr[-2000:]}")
    return r


def masks(png):
    rgb = image.imread(png)[:, :, :3].astype(float)
    hsv = colors.rgb_to_hsv(rgb)
    hue, sat, val = hsv[:, :, 0] * 360, hsv[:, :, 1], hsv[:, :, 2]
    return {
        "robot": (hue >= 20) & (hue <= 40) & (sat > 0.5) & (val > 0.35),
        "obstacle": (hue >= 205) & (hue <= 230) & (sat > 0.25) & (val > 0.3),
        "trace": (hue >= 285) & (hue <= 315) & (sat > 0.4) & (val > 0.4),
    }


def tree_state(dom):
    """The body's data-tree attribute in a dumped DOM ("shown", "hidden" or None)."""
    key = 'data-tree="'
    at = dom.find(key, dom.find("<body"))
    return dom[at + len(key):dom.find('"', at + len(key))] if at >= 0 else None


def point_page(lesplan, work, env):
    run = os.path.join(work, env)
    subprocess.run([lesplan, "plan", "--env", env, "--seed", "1", "--iterations", "3000",
                    "--time", "600", "--quiet", "--out", run], check=True)
    page = os.path.join(work, env + ".html")
    subprocess.run([lesplan, "view", run, "-o", page], check=True)
    return "file://" + os.path.abspath(page)


def tree_defaults(exe, lesplan, work, log, robot_dom, failures):
    """The tree's default: hidden for the robot and above 3 dimensions, shown in 2-D."""
    if tree_state(robot_dom) != "hidden":
        failures.append(f"panda-shelf: the tree is {tree_state(robot_dom)}, not hidden, at first")
    url6 = point_page(lesplan, work, "potential-6d")
    for hash_, want in (("#t=0", "hidden"), ("#t=0&tree=1", "shown")):
        got = tree_state(browser(exe, ["--dump-dom"], url6 + hash_, log).stdout)
        if got != want:
            failures.append(f"potential-6d{hash_}: the tree is {got}, not {want}")
    png = os.path.join(work, "potential-6d.png")
    browser(exe, [f"--screenshot={png}"], url6 + "#t=0", log)
    rgb = image.imread(png)[:, :, :3].astype(float)
    hsv = colors.rgb_to_hsv(rgb)
    hue = hsv[:, :, 0] * 360
    red = int((((hue <= 8) | (hue >= 352)) & (hsv[:, :, 1] > 0.6) & (hsv[:, :, 2] > 0.5)).sum())
    print(f"potential-6d path pixels at first: {red}")
    if red < 200:
        failures.append(f"potential-6d: only {red} path pixels at first (expected >= 200)")
    url2 = point_page(lesplan, work, "potential-2d")
    got = tree_state(browser(exe, ["--dump-dom"], url2 + "#t=0", log).stdout)
    if got != "shown":
        failures.append(f"potential-2d: the tree is {got}, not shown, at first")


def main():
    lesplan, work = sys.argv[1], sys.argv[2]
    exe = chromium()
    if exe is None:
        print("SKIPPED: Chromium is not installed (tools/install-deps installs Debian's chromium)")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = os.path.join(work, "panda-shelf")
    subprocess.run([lesplan, "plan", "--env", "panda-shelf", "--seed", "1", "--iterations", "6000",
                    "--time", "600", "--quiet", "--out", run], check=True)
    page = os.path.join(work, "panda-shelf.html")
    subprocess.run([lesplan, "view", run, "-o", page], check=True)
    url = "file://" + os.path.abspath(page)
    log = os.path.join(work, "chromium.log")
    failures = []

    dom = browser(exe, ["--dump-dom"], url + "#t=0", log).stdout
    if 'data-status="ready"' not in dom:
        failures.append("the page did not reach data-status=ready")
    start = dom.find('<pre id="errors"')
    box = dom[dom.find(">", start) + 1:dom.find("</pre>", start)] if start >= 0 else None
    if box is None:
        failures.append("no error box in the page")
    elif box.strip():
        failures.append("JavaScript errors: " + box.strip())

    shots = {}
    for t in ("0", "1"):
        png = os.path.join(work, f"t{t}.png")
        r = browser(exe, [f"--screenshot={png}"], f"{url}#t={t}", log)
        for line in r.stderr.splitlines():
            if "CONSOLE" in line and "Uncaught" in line:
                failures.append("JavaScript error in Chromium's log: " + line)
        shots[t] = masks(png)
    counts = {k: int(v.sum()) for k, v in shots["0"].items()}
    print(f"pixels at t=0: {counts}")
    for what, least in (("robot", 1500), ("obstacle", 20000), ("trace", 300)):
        if counts[what] < least:
            failures.append(f"only {counts[what]} {what} pixels at t=0 (expected >= {least})")
    moved = int((shots["0"]["robot"] ^ shots["1"]["robot"]).sum())
    print(f"robot pixels that differ between t=0 and t=1: {moved}")
    if moved < 500:
        failures.append(f"scrubbing to the end changed only {moved} robot pixels")
    tree_defaults(exe, lesplan, work, log, dom, failures)
    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
