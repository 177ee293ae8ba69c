"""Fixtures for the live page: a real `cogplan serve` (tests/serving.py) and a headless Chromium driven by selenium."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from serving import launched

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
PAGE_TOKEN = "page-test-token"


@pytest.fixture(scope="session")
def chromium() -> None:
    """Chromium and chromedriver are here: a failure on CI, a skip elsewhere."""
    missing = [str(path) for path in (CHROMIUM, CHROMEDRIVER) if not path.exists()]
    if missing:
        why = f"the live page's browser tests need Chromium and chromedriver: {', '.join(missing)} missing " \
              "(apt-get install chromium chromium-driver)"
        if os.environ.get("CI"):
            pytest.fail(why)
        pytest.skip(why)


@pytest.fixture(scope="module")
def live_server(chromium, tmp_path_factory):
    """A `cogplan serve` with its defaults (the kitchen; PyBullet unless a session says): a serving.Served."""
    with launched(tmp_path_factory.mktemp("serve")) as served:
        yield served


@pytest.fixture(scope="module")
def token_server(chromium, tmp_path_factory):
    """A `cogplan serve --token` whose sessions are symbolic unless they say, and its token."""
    with launched(tmp_path_factory.mktemp("serve-token"), "--token", PAGE_TOKEN, "--backend", "symbolic") as served:
        yield served, PAGE_TOKEN


@pytest.fixture
def browser(chromium):
    """Headless Chromium with Debian's chromedriver (selenium-manager is not asked to fetch anything)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,900"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=options)
    driver.set_script_timeout(10)
    yield driver
    driver.quit()
