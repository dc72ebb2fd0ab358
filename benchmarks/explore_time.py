"""The explorer page's run() and time to ready, in headless Chromium (the browser tests'
options), measured in the page with performance.now(). Not a Google Benchmark: the work is the
browser's WebAssembly.

    /usr/bin/python3 benchmarks/explore_time.py [PAGE.html]

Without a page it writes the benchmark bicycle's (build/app/whipple explore). It opens the page
5 times and prints, for each, window.whippleExplorer.readyMilliseconds (from opening the page
to its first run shown) and the median of 20 section 8 runs' lastRunMilliseconds() (the
module's run and its summary, docs/explore.md).
"""
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "browser"))
from browser_page import start_browser  # noqa: E402

WHIPPLE = os.environ.get("WHIPPLE_EXECUTABLE", str(pathlib.Path("build/app/whipple").resolve()))

READY = """
const done = arguments[arguments.length - 1];
window.whippleExplorer.ready.then(() => done(window.whippleExplorer.readyMilliseconds), (e) => done(String(e)));
"""
RUNS = """
const times = [];
window.whippleExplorer.setStart({speed: 4.6, lean_rate: 0.5, duration: 5});
for (let i = 0; i < 20; ++i) { window.whippleExplorer.run(); times.push(window.whippleExplorer.lastRunMilliseconds()); }
return times;
"""


def main():
    with tempfile.TemporaryDirectory() as folder:
        page = sys.argv[1] if len(sys.argv) > 1 else str(pathlib.Path(folder) / "explore.html")
        if len(sys.argv) <= 1:
            subprocess.run([WHIPPLE, "explore", "--output", page], check=True, capture_output=True)
        browser = start_browser()
        try:
            for _ in range(5):
                browser.get(pathlib.Path(page).resolve().as_uri())
                ready = browser.execute_async_script(READY)
                runs = browser.execute_script(RUNS)
                print(f"ready {ready:.0f} ms, section 8 run() median {statistics.median(runs):.1f} ms "
                      f"(min {min(runs):.1f}, max {max(runs):.1f})")
        finally:
            browser.quit()


if __name__ == "__main__":
    main()
