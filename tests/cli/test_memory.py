"""The household memory from the command line: shells, a server and `cogplan memory` sharing one file."""

from __future__ import annotations

import json
import os
import subprocess

from paths import COGPLAN
from serving import launched


def shell_process(tmp_path, memory, name: str) -> subprocess.Popen:
    """A real `cogplan shell --json` on the symbolic kitchen, reading its lines from standard input."""
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path / "runs"), "XDG_STATE_HOME": str(tmp_path / f"state-{name}")}
    return subprocess.Popen([str(COGPLAN), "shell", "--json", "--backend", "symbolic", "--memory", str(memory)],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def talk(process: subprocess.Popen, lines: list[str]) -> list[dict]:
    out, err = process.communicate("".join(f"{line}\n" for line in lines), timeout=300)
    assert process.returncode == 0 and "Traceback" not in err, err
    return [json.loads(line) for line in out.splitlines()]


def test_a_habit_told_to_one_shell_is_used_by_a_shell_started_after_it(tmp_path):
    memory = tmp_path / "memory.sqlite3"
    told = talk(shell_process(tmp_path, memory, "one"), ["we keep the cups on the sofa", ":habits"])
    assert told[0]["answer"]["text"] == "noted: cups go on sofa"
    assert [h["text"] for h in told[1]["habits"]] == ["cups go on sofa"]
    used = talk(shell_process(tmp_path, memory, "two"),
                [":habits", "put the red cup away", ":forget cups", ":habits", "put the blue cup away"])
    assert [h["text"] for h in used[0]["habits"]] == ["cups go on sofa"]
    assert used[1]["goals"] == [["(on red_cup sofa)"]] and used[1]["success"]
    assert used[2] == {"meta": ":forget", "habits": []} and used[3] == {"meta": ":habits", "habits": []}
    assert used[4]["goals"] != [["(on blue_cup sofa)"]]  # forgotten: away is where it was before any habit


def test_two_shells_telling_habits_at_once_both_keep_every_one(tmp_path, cogplan):
    memory = tmp_path / "memory.sqlite3"
    lines = {"one": ["we keep the cups on the sofa", "bowls go on the table", "apples go in the fridge",
                     "the ball lives on the bookshelf"],
             "two": ["sponges go in the sink", "books go on the coffee table", "pens go in the drawer",
                     "knives go on the counter"]}
    shells = {name: shell_process(tmp_path, memory, name) for name in lines}
    replies = {name: talk(shells[name], lines[name]) for name in lines}
    for name, said in replies.items():
        assert all(reply["answer"]["text"].startswith("noted:") and reply["error"] is None for reply in said), said
    status, listing, _ = cogplan("memory", "list", "--memory", str(memory), "--json")
    assert status == 0
    assert sorted(h["what"] for h in listing["habits"]) == \
        sorted(["cups", "bowls", "apples", "ball", "sponges", "books", "pens", "knives"])


def test_a_restarted_server_uses_the_habits_told_before_it_stopped(tmp_path):
    memory = tmp_path / "memory.sqlite3"
    options = ("--backend", "symbolic", "--memory", str(memory))
    with launched(tmp_path, *options) as served:
        status, session = served.request("POST", "/api/sessions", {})
        assert status == 201
        status, told = served.request("POST", f"/api/sessions/{session['id']}/commands",
                                      {"command": "books go on the sofa"}, timeout=60)
        assert status == 200 and told["answer"]["text"] == "noted: books go on sofa"
    with launched(tmp_path, *options) as again:
        status, session = again.request("POST", "/api/sessions", {})
        path = f"/api/sessions/{session['id']}"
        assert status == 201
        assert again.request("GET", f"{path}/habits")[1]["habits"][0]["text"] == "books go on sofa"
        status, put = again.request("POST", f"{path}/commands", {"command": "put the red book away"}, timeout=60)
        assert status == 200 and put["goals"] == [["(on red_book sofa)"]] and put["success"]
        status, left = again.request("POST", f"{path}/forget", {"what": "books"})
        assert status == 200 and left["habits"] == []


def test_no_memory_reads_nothing_and_leaves_the_store_untouched(tmp_path, cogplan, monkeypatch):
    memory = tmp_path / "memory.sqlite3"
    status, told, _ = cogplan("run", "we keep the cups on the sofa", "--backend", "symbolic", "--memory", str(memory),
                              "--json")
    assert status == 0 and told["habits"][0]["where"] == "sofa"
    files = {path.name: path.read_bytes() for path in tmp_path.glob("memory.sqlite3*")}
    monkeypatch.setenv("COGPLAN_MEMORY", str(memory))  # the default now: --no-memory must still keep clear of it
    status, clean, _ = cogplan("run", "books go on the sofa. put the red cup away", "--backend", "symbolic",
                               "--no-memory", "--json")
    assert status == 0 and [h["what"] for h in clean["habits"]] == ["books"]
    assert clean["goals"] != [["(on red_cup sofa)"]]  # the cups' habit was not read
    assert {path.name: path.read_bytes() for path in tmp_path.glob("memory.sqlite3*")} == files
    status, listing, _ = cogplan("memory", "list", "--json")
    assert status == 0 and [h["what"] for h in listing["habits"]] == ["cups"]


def test_memory_list_forget_export_and_import(tmp_path, cogplan):
    memory = str(tmp_path / "memory.sqlite3")
    for told in ("we keep the cups on the sofa", "books go on the coffee table"):
        assert cogplan("run", told, "--backend", "symbolic", "--memory", memory, "--json")[0] == 0
    status, text, _ = cogplan("memory", "list", "--memory", memory)
    assert status == 0 and "cups go on sofa" in text and "named places: none" in text
    status, exported, _ = cogplan("memory", "export", str(tmp_path / "kept.json"), "--memory", memory, "--json")
    assert status == 0 and exported["counts"] == {"habit": 2, "place": 0, "preference": 0}
    status, forgot, _ = cogplan("memory", "forget", "red cup", "--memory", memory, "--json")
    assert status == 0 and [f["text"] for f in forgot["forgotten"]] == ["cups go on sofa"]
    assert [h["what"] for h in forgot["habits"]] == ["books"]
    status, text, _ = cogplan("memory", "forget", "--all", "--memory", memory)
    assert status == 0 and text.strip() == "forgotten: books go on coffee_table"
    status, imported, _ = cogplan("memory", "import", str(tmp_path / "kept.json"), "--memory", memory, "--json")
    assert status == 0 and imported["imported"] == {"habit": 2, "place": 0, "preference": 0}
    assert [h["text"] for h in imported["habits"]] == ["cups go on sofa", "books go on coffee_table"]
    status, put, _ = cogplan("run", "put the blue cup away", "--backend", "symbolic", "--memory", memory, "--json")
    assert status == 0 and put["goals"] == [["(on blue_cup sofa)"]]


def test_memory_errors_have_a_kind_and_an_exit_status(tmp_path, cogplan):
    broken = tmp_path / "broken.sqlite3"
    broken.write_text("not sqlite\n" * 100)
    status, answer, err = cogplan("memory", "list", "--memory", str(broken), "--json")
    assert status == 12 and answer["error"]["kind"] == "memory_unusable" and "not a database" in err
    status, answer, _ = cogplan("run", "put the ball on the table", "--backend", "symbolic", "--memory", str(broken),
                                "--json")
    assert status == 12 and answer["error"]["kind"] == "memory_unusable"
    (tmp_path / "bad.json").write_text('{"format": "cogplan-memory", "version": 1}')
    status, answer, _ = cogplan("memory", "import", str(tmp_path / "bad.json"), "--memory", str(tmp_path / "m"),
                                "--json")
    assert status == 2 and answer["error"]["kind"] == "usage" and "household" in answer["error"]["message"]
    status, answer, _ = cogplan("memory", "forget", "--memory", str(tmp_path / "m"), "--json")
    assert status == 2 and "--all" in answer["error"]["message"]
    status, _, err = cogplan("memory", "list")
    assert status == 2 and "COGPLAN_MEMORY is off" in err
    status, answer, _ = cogplan("run", "x", "--memory", "a", "--no-memory", "--json")
    assert status == 2 and answer["error"]["kind"] == "usage"
    status, answer, _ = cogplan("run", "x", "--server", "http://127.0.0.1:9", "--memory", "a", "--json")
    assert status == 2 and "keeps the household memory it was started with" in answer["error"]["message"]


# --- named places and preferences ------------------------------------------------------------------------------


def test_a_named_place_told_to_one_shell_is_used_by_a_shell_started_after_it(tmp_path, cogplan):
    memory = tmp_path / "memory.sqlite3"
    told = talk(shell_process(tmp_path, memory, "one"), ["the coffee table is our reading table",
                                                          "I prefer the blue cup"])
    assert told[0]["answer"]["text"] == "noted: 'the reading table' is the coffee table"
    assert told[0]["told"][0]["thing"] == "coffee_table" and told[0]["error"] is None
    assert told[1]["answer"]["text"] == "noted: your preferred cup is the blue cup"
    used = talk(shell_process(tmp_path, memory, "two"), ["put the blue book on the reading table", "bring me a cup",
                                                         ":forget reading table", ":forget my preferred cup"])
    assert used[0]["goals"] == [["(on blue_book coffee_table)"]] and used[0]["success"]
    assert used[1]["goals"] == [["(delivered blue_cup)"]] and used[1]["chosen"] == ["the blue cup: your preferred cup"]
    status, listing, _ = cogplan("memory", "list", "--memory", str(memory), "--json")
    assert status == 0 and listing["places"] == [] and listing["preferences"] == []


def test_parse_shows_the_households_name_and_preference(tmp_path, cogplan):
    memory = str(tmp_path / "memory.sqlite3")
    for told in ("we call the bowl the fruit bowl", "call the sofa the comfy spot", "my favourite cup is the blue one"):
        assert cogplan("run", told, "--backend", "symbolic", "--memory", memory, "--json")[0] == 0
    status, text, _ = cogplan("parse", "put the red cup on the comfy spot", "--memory", memory)
    assert status == 0 and "named by the household 'the comfy spot' is the sofa" in text
    assert "(on red_cup sofa)" in text
    status, parsed, _ = cogplan("parse", "bring me the cup", "--memory", memory, "--json")
    phrase = parsed["explanation"]["noun_phrases"][0]
    assert status == 0 and phrase["names"] == ["blue_cup"] and "your preferred cup" in phrase["why"]
    status, clean, _ = cogplan("parse", "put the red cup on the comfy spot", "--no-memory", "--json")
    assert status != 0 and clean["error"]["kind"] == "unknown_object"
    status, forgot, _ = cogplan("memory", "forget", "cup", "--memory", memory, "--json")
    assert status == 0 and [f["kind"] for f in forgot["forgotten"]] == ["preference"]
    status, forgot, _ = cogplan("memory", "forget", "the fruit bowl", "--memory", memory, "--json")
    assert status == 0 and [f["kind"] for f in forgot["forgotten"]] == ["place"]


def test_a_name_for_what_the_room_lacks_or_already_names_is_refused_and_nothing_kept(tmp_path, cogplan):
    memory = str(tmp_path / "memory.sqlite3")
    status, answer, _ = cogplan("run", "the vase is our fruit bowl", "--backend", "symbolic", "--memory", memory,
                                "--json")
    assert status != 0 and answer["error"]["kind"] == "unknown_object" and "vase" in answer["error"]["message"]
    status, answer, _ = cogplan("run", "call the bowl the red cup", "--backend", "symbolic", "--memory", memory,
                                "--json")
    assert status != 0 and answer["error"]["kind"] == "invalid_goal" and "already" in answer["error"]["message"]
    status, listing, _ = cogplan("memory", "list", "--memory", memory, "--json")
    assert status == 0 and listing["places"] == [] and listing["preferences"] == []


def test_a_restarted_server_uses_the_name_told_before_it_stopped(tmp_path):
    memory = tmp_path / "memory.sqlite3"
    options = ("--backend", "symbolic", "--memory", str(memory))
    with launched(tmp_path, *options) as served:
        status, session = served.request("POST", "/api/sessions", {})
        status, told = served.request("POST", f"/api/sessions/{session['id']}/commands",
                                      {"command": "the sofa is our comfy spot"}, timeout=60)
        assert status == 200 and told["answer"]["text"] == "noted: 'the comfy spot' is the sofa"
    with launched(tmp_path, *options) as again:
        status, session = again.request("POST", "/api/sessions", {})
        status, put = again.request("POST", f"/api/sessions/{session['id']}/commands",
                                    {"command": "put the ball on our comfy spot"}, timeout=60)
        assert status == 200 and put["goals"] == [["(on ball sofa)"]] and put["success"]
