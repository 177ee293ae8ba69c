"""The live page in a real (headless) Chromium against a real `cogplan serve`: what it draws while a command runs.

The page keeps what it has drawn in `window.cogplanView` (updated where it draws, not where
messages arrive); the tests read that and the page's own elements.
"""

from __future__ import annotations

import time

import pytest
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

COMMAND = "Pick up the red cup and place it on the table"
LONG_COMMAND = "heat the tomato in the microwave and put it on the table"


def wait_for(browser, script: str, timeout: float, what: str):
    """Poll a script until it returns something true; fail with what the page shows."""
    deadline = time.monotonic() + timeout
    while True:
        value = browser.execute_script(script)
        if value:
            return value
        if time.monotonic() > deadline:
            pytest.fail(f"{what} within {timeout:g} s; the page has drawn: {drawn(browser)}")
        time.sleep(0.1)


def drawn(browser) -> dict:
    return browser.execute_script("return window.cogplanView || {}")


def wait_until_connected(browser) -> None:
    wait_for(browser, "return window.cogplanView && cogplanView.connection === 'connected'", 20, "the page did not connect")


def open_session(server, browser, backend: str, **settings) -> dict:
    status, session = server.request("POST", "/api/sessions", {"backend": backend, **settings})
    assert status == 201, session
    assert session["backend"] == backend
    browser.get(f"{server.url}/?session={session['id']}")
    wait_until_connected(browser)
    return session


def send(browser, command: str, button: bool = False) -> None:
    box = browser.find_element(By.ID, "command")
    box.clear()
    box.send_keys(command)
    if button:
        browser.find_element(By.ID, "send").click()
    else:
        box.send_keys(Keys.ENTER)


def wait_for_run_end(browser, timeout: float, runs: int = 1) -> dict:
    wait_for(browser, f"return cogplanView.runs >= {runs}", timeout, "the run's end was not shown")
    return drawn(browser)


def plan_shown(browser) -> dict:
    def texts(selector: str) -> list[str]:
        return [item.text for item in browser.find_elements(By.CSS_SELECTOR, selector)]

    return {"headings": texts("#plan li.stage"), "done": texts("#plan li.done"), "dropped": texts("#plan li.dropped")}


def assert_run_was_drawn(browser, view: dict) -> None:
    """The tree changed as it ticked, the plan filled and was carried out, the trace grew, the account came."""
    assert view["trees"] >= 2, view
    changing = {name: seen for name, seen in view["nodeStatuses"].items() if "RUNNING" in seen and len(seen) >= 2}
    assert changing, f"no node was drawn running and then in another status: {view['nodeStatuses']}"
    assert any("SUCCESS" in seen for seen in changing.values()), changing
    steps = browser.find_elements(By.CSS_SELECTOR, "#plan li.step:not(.dropped)")
    assert len(steps) >= 2, [step.text for step in steps]
    assert any("(pick red_cup" in step.text for step in steps)
    assert all("done" in step.get_attribute("class").split() for step in steps), [s.get_attribute("class") for s in steps]
    assert view["currentSteps"], "no plan step was drawn as the current one while the command ran"
    trace = [line.text for line in browser.find_elements(By.CSS_SELECTOR, "#trace li")]
    assert any(line.startswith("action start") or "action start" in line for line in trace), trace
    assert "succeeded" in trace[-1], trace[-1]
    account = browser.find_element(By.ID, "account").text
    assert "Done" in account and "red_cup" in account, account
    assert view["result"]["success"] is True and view["result"]["error"] is None
    assert browser.find_element(By.ID, "busy").text == "idle"


def test_a_page_without_a_session_starts_one(live_server, browser):
    browser.get(live_server.url + "/")
    wait_until_connected(browser)
    session_id = wait_for(browser, "return new URLSearchParams(location.search).get('session')", 5,
                          "the address does not name the new session")
    status, session = live_server.request("GET", f"/api/sessions/{session_id}")
    assert status == 200 and session["id"] == session_id and session["running"] is False
    assert browser.find_element(By.ID, "connection").text == "connected"
    assert session_id in browser.find_element(By.ID, "session-info").text


def test_a_page_for_a_session_that_is_gone_offers_a_new_one(live_server, browser):
    browser.get(f"{live_server.url}/?session=gone")
    wait_for(browser, "return window.cogplanView && cogplanView.connection === 'lost'", 10,
             "a page for an unknown session did not say so")
    line = browser.find_element(By.ID, "connection")
    assert "no session 'gone'" in line.text
    line.find_element(By.LINK_TEXT, "start a new session").click()
    wait_until_connected(browser)
    assert "session=gone" not in browser.current_url and "session=" in browser.current_url


def test_a_page_given_the_token_sends_it_with_every_request(token_server, browser):
    served, token = token_server
    browser.get(f"{served.url}/?token={token}")
    wait_until_connected(browser)
    assert f"token={token}" in browser.current_url and "session=" in browser.current_url
    send(browser, COMMAND)
    wait_for_run_end(browser, 30)
    assert "Done" in browser.find_element(By.ID, "account").text

    browser.get(served.url + "/")
    wait_for(browser, "return window.cogplanView && cogplanView.connection === 'lost'", 10,
             "a page without the token did not say it cannot go on")
    assert "token" in browser.find_element(By.ID, "connection").text


def test_a_symbolic_run_is_drawn_as_it_ticks(live_server, browser):
    open_session(live_server, browser, "symbolic")
    assert "no camera" in browser.find_element(By.ID, "camera-note").text
    assert not browser.find_element(By.ID, "camera").is_displayed()
    send(browser, COMMAND)
    view = wait_for_run_end(browser, 45)
    assert_run_was_drawn(browser, view)
    assert view["frames"] == 0


@pytest.mark.parametrize("name", ["localhost", "127.0.0.1"])
def test_the_page_drives_the_server_by_either_loopback_name(live_server, browser, name):
    """The page's own requests (Host NAME, Origin http://NAME:PORT) pass the Host and Origin checks."""
    status, session = live_server.request("POST", "/api/sessions", {"backend": "symbolic"})
    port = live_server.url.rsplit(":", 1)[1]
    browser.get(f"http://{name}:{port}/?session={session['id']}")
    wait_until_connected(browser)
    send(browser, COMMAND)
    view = wait_for_run_end(browser, 45)
    assert view["result"]["success"] is True and "Done" in browser.find_element(By.ID, "account").text
    assert "refused" not in live_server.output()


def test_a_replan_shows_the_plan_it_replaced(live_server, browser):
    open_session(live_server, browser, "symbolic", fail=["pick=4"])  # past its retries: the stage is replanned
    send(browser, COMMAND)
    view = wait_for_run_end(browser, 45)
    assert view["result"]["replans"] == 1 and "Replanned" in browser.find_element(By.ID, "account").text
    shown = plan_shown(browser)
    assert shown == {"headings": ["stage 1", "stage 1 · replanned from what was seen", "stage 2"],
                     "done": ["(navigate kitchen counter)", "(pick red_cup counter)", "(navigate counter table)",
                              "(place red_cup table)"],
                     "dropped": ["(pick red_cup counter)"]}, shown
    browser.refresh()  # a late viewer sees the same, from the hello alone
    wait_for(browser, "return window.cogplanView && cogplanView.hellos === 1 && cogplanView.runs === 1", 20,
             "the reloaded page did not show the run's end")
    assert plan_shown(browser) == shown


@pytest.mark.pybullet
@pytest.mark.slow
def test_a_pybullet_run_shows_the_camera_and_refuses_a_second_command(live_server, browser):
    open_session(live_server, browser, "pybullet")
    send(browser, COMMAND, button=True)
    wait_for(browser, "return cogplanView.busy && cogplanView.trees > 0", 20, "the run did not start drawing")
    send(browser, "Pick up the blue cup")
    wait_for(browser, "return document.getElementById('busy').textContent.includes('the session is busy')", 10,
             "a second command was not refused as busy")
    assert browser.find_element(By.ID, "command").get_attribute("value") == "Pick up the blue cup"
    view = wait_for_run_end(browser, 55)
    assert_run_was_drawn(browser, view)
    camera = browser.find_element(By.ID, "camera")
    assert camera.is_displayed() and camera.get_attribute("src").startswith("data:image/jpeg;base64,")
    assert view["distinctFrames"] >= 2, view
    assert browser.execute_script("return document.getElementById('camera').naturalWidth") > 0


@pytest.mark.pybullet
@pytest.mark.slow
def test_a_page_reloaded_mid_run_picks_the_run_up(live_server, browser):
    open_session(live_server, browser, "pybullet")
    send(browser, LONG_COMMAND)  # a minute of simulated heating: still running when the page is back
    wait_for(browser, "return cogplanView.busy && cogplanView.trees > 0 && cogplanView.frames > 0", 25,
             "the run did not start drawing")
    browser.refresh()
    wait_for(browser, "return window.cogplanView && cogplanView.hellos === 1", 20, "the reloaded page got no hello")
    view = drawn(browser)
    assert view["helloRunning"] is True, "the run ended before the page came back; nothing was picked up"
    wait_for(browser, "return cogplanView.trees > 0 && cogplanView.traceLines > 1", 5,
             "the reloaded page did not draw the tree and trace the hello brought")
    view = wait_for_run_end(browser, 120)
    assert browser.find_element(By.ID, "connection").text == "connected"
    assert "Done" in browser.find_element(By.ID, "account").text
    assert view["frames"] >= 1 and view["result"]["success"] is True
