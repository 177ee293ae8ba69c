"""`cogplan parse` shows each language pass's output in order, as text and as JSON."""

from cogplan.language.passes.order import PASS_ORDER


def test_parse_json_lists_each_pass_and_its_output(cogplan):
    status, out, _ = cogplan("parse", "put the red cup next to the bowl", "--json")
    assert status == 0
    assert [p["pass"] for p in out["passes"]] == list(PASS_ORDER)
    places = next(p["output"] for p in out["passes"] if p["pass"] == "places")
    assert places[0]["groups"][0]["rules"] == ["beside"] and places[0]["groups"][0]["destination"] == "counter"
    assert out["passes"][-1]["output"] == [["place red_cup on counter"]]


def test_parse_text_shows_the_passes_where_a_reading_can_be_followed(cogplan):
    status, out, _ = cogplan("parse", "put the red cup and the blue cup in the sink")
    assert status == 0
    lines = out.splitlines()
    frames = lines.index("pass 3 frames:")
    assert lines[frames + 1] == "  clause 1 'put': object the red cup | object the blue cup, destination the sink, relation in"
    share = lines.index("pass 7 share:")
    assert lines[share + 1] == ("  clause 1 'put': object red_cup, destination sink, relation in | "
                                "object blue_cup, destination sink, relation in")


def test_a_refused_command_shows_the_passes_up_to_the_one_that_refused(cogplan):
    status, out, err = cogplan("parse", "pick up the ball, then put the dragon in the sink", "--json")
    assert status != 0 and out["error"]["kind"] == "unknown_object"
    names = [p["pass"] for p in out["passes"]]
    assert names == list(PASS_ORDER)
    assert out["passes"][-1]["output"]["clause"] == 2 and "dragon" in out["passes"][-1]["output"]["error"]
    frames = next(p["output"] for p in out["passes"] if p["pass"] == "frames")
    assert [c["groups"][0]["object"] for c in frames] == ["the ball", "the dragon"]  # the failing clause as read
    status, text, err = cogplan("parse", "pick up the ball and dance")
    assert status != 0 and "pass 2 clauses:" in text and "failed: cogplan found no robot action in 'dance'" in text
    assert "pass 3" not in text and "dance" in err


READERS = ["corrections", "addressee", "household", "habits", "habit destinations", "constraints", "conditions", "clearing", "question", "shorthand"]


def test_parse_json_lists_what_each_reader_did_before_the_passes(cogplan):
    status, out, _ = cogplan("parse", "we keep the cups in the drawer. put the red cup away, but leave the bowl alone",
                             "--json")
    assert status == 0 and list(out).index("readers") < list(out).index("passes")
    said = {found["reader"]: found["output"] for found in out["readers"]}
    assert [found["reader"] for found in out["readers"]] == READERS
    assert said["habits"]["stated"] == ["cups go in drawer"] and said["constraints"]["untouched"] == ["bowl"]
    assert said["habit destinations"]["text"].startswith("put the red cup in drawer")
    assert out["goals"] == [["(in red_cup drawer)"]]


def test_parse_text_shows_the_readers_then_the_passes(cogplan):
    status, out, _ = cogplan("parse", "put the red cup next to the bowl, then take the red book to the table")
    lines = out.splitlines()
    assert status == 0
    assert [line.split(":")[0] for line in lines if line.startswith("reader ")] == [
        f"reader {n} {name}" for n, name in enumerate(READERS, 1)]
    assert lines.index("reader 10 shorthand: -") < lines.index("pass 1 normalise:")


def test_a_refused_command_shows_the_readers_too(cogplan):
    status, out, _ = cogplan("parse", "pick up the ball, then put the dragon in the sink", "--json")
    assert status != 0 and [found["reader"] for found in out["readers"]] == READERS
    status, out, _ = cogplan("parse", "we keep the unicorns in the drawer", "--json")
    assert status != 0 and out["passes"] == [] and out["readers"][3]["reader"] == "habits"
    assert "unicorns" in out["readers"][3]["output"]["error"] and out["error"]["kind"] == "unknown_object"
    status, text, _ = cogplan("parse", "we keep the unicorns in the drawer")
    assert status != 0 and "reader 4 habits: error" in text and "unicorns" in text and "pass 1" not in text
