"""What the browser tests of whipple's pages share: headless Chromium with the network off (a
proxy on a closed port takes every connection), a module-wide browser fixture, and loading a
page until its hook's `ready` promise settles. Chromium, chromedriver and selenium are
required: where they are missing these tests fail, not skip (docs/animation.md, "Tests")."""
import os
import pathlib

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

WHIPPLE = os.environ.get("WHIPPLE_EXECUTABLE", "whipple")
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def start_browser():
    """Headless Chromium with the network off: every connection goes to a proxy on a closed port."""
    # Fail, not skip, where the browser is missing: these tests are the pages' only check.
    assert os.path.exists(CHROMIUM), f"{CHROMIUM} is missing (Debian: chromium)"
    assert os.path.exists(CHROMEDRIVER), f"{CHROMEDRIVER} is missing (Debian: chromium-driver)"
    options = webdriver.ChromeOptions()
    for argument in ("--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                     "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>", "--window-size=1000,700"):
        options.add_argument(argument)
    options.binary_location = CHROMIUM
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_script_timeout(60)
    return driver


@pytest.fixture(scope="module")
def browser():
    driver = start_browser()
    yield driver
    driver.quit()


def load(browser, page, hook="whippleViewer"):
    """Opens the page from disk and waits for window.<hook>.ready; answers the console's errors."""
    browser.get(pathlib.Path(page).resolve().as_uri())
    answer = browser.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        f"window.{hook}.ready.then(() => done(true), (e) => done(String(e)));")
    assert answer is True, answer
    return [entry for entry in browser.get_log("browser") if entry["level"] == "SEVERE"]
