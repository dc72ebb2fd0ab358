"""The animation page's frame time while it plays, in headless Chromium with software rendering
(SwiftShader), measured in the page. Not a Google Benchmark: the work is the browser's.

    /usr/bin/python3 benchmarks/frame_time.py [PAGE.html]

Without a page it writes the section 8 run's (build/app/whipple simulate --animation). Two
measurements (docs/performance.md, "The animation page"):
- playing: the intervals between requestAnimationFrame callbacks over 5 s of play, the page's
  own loop drawing each frame; 16.7 ms is the display's 60 Hz, so a median at it means the page
  keeps up;
- the work of one frame: show(t) and render() through seek(t), followed by the read of one pixel
  (gl.readPixels waits for the drawing to finish) so that the software renderer's work is counted, at 300 times spread over the run, with the processor time the browser's processes spent on
  them (steadier than the wall clock on a shared machine).
"""
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "browser"))
from browser_page import load, start_browser  # noqa: E402

WHIPPLE = os.environ.get("WHIPPLE_EXECUTABLE", str(pathlib.Path("build/app/whipple").resolve()))

PLAYING = """
const done = arguments[arguments.length - 1];
const stamps = [];
function record(now) {
  stamps.push(now);
  if (now - stamps[0] < 5000) requestAnimationFrame(record); else { window.whippleViewer.pause(); done(stamps); }
}
window.whippleViewer.play();
requestAnimationFrame(record);
"""

FRAMES = 300
WORK = f"const FRAMES = {FRAMES};" + """
const gl = document.querySelector("canvas").getContext("webgl");
const viewer = window.whippleViewer, times = [], pixel = new Uint8Array(4);
for (let k = 0; k < FRAMES; ++k) {
  const start = performance.now();
  viewer.seek(viewer.duration * k / (FRAMES - 1));
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  times.push(performance.now() - start);
}
return times;
"""


def browser_cpu_seconds(driver):
    """The processor time used so far by the browser's processes (chromedriver's descendants),
    from /proc: on a machine shared with other work, steadier than the wall-clock times."""
    parents = {}
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(stat.parent.name)] = (int(fields[1]), int(fields[11]) + int(fields[12]))
    root, total = driver.service.process.pid, 0
    for pid, (parent, ticks) in parents.items():
        while parent not in (0, 1, root) and parent in parents:
            parent = parents[parent][0]
        if parent == root:
            total += ticks
    return total / os.sysconf("SC_CLK_TCK")


def percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def report(name, values):
    print(f"{name}: {len(values)} frames, median {statistics.median(values):.2f} ms, "
          f"95th percentile {percentile(values, 0.95):.2f} ms, largest {max(values):.2f} ms")


def main():
    with tempfile.TemporaryDirectory() as folder:
        page = sys.argv[1] if len(sys.argv) > 1 else os.path.join(folder, "section8.html")
        if len(sys.argv) == 1:
            subprocess.run([WHIPPLE, "simulate", "--animation", page], check=True, capture_output=True)
        driver = start_browser()
        try:
            errors = load(driver, page)
            assert errors == [], errors
            stamps = driver.execute_async_script(PLAYING)
            report("playing, interval between frames", [b - a for a, b in zip(stamps, stamps[1:])])
            before = browser_cpu_seconds(driver)
            report("one frame's work (seek, render, read back)", driver.execute_script(WORK))
            print(f"the browser's processor time a frame of that work: "
                  f"{1000 * (browser_cpu_seconds(driver) - before) / FRAMES:.2f} ms")
        finally:
            driver.quit()


if __name__ == "__main__":
    main()
