"""What ParsedCommand explains: tokens, verb frames, grounded phrases and why, as JSON and as text."""

import json

from goal_layer import parse_command


def test_explanation_names_tokens_frames_and_reasons(kitchen):
    parsed = parse_command("Please pick up the red mug on the counter, then put it in the sink", kitchen)
    tokens = parsed.explanation.tokens
    assert tokens[0].text == "please" and tokens[0].filler
    assert {"text", "lemma", "pos", "dep"} <= set(parsed.to_json()["explanation"]["tokens"][0])
    assert [f.sense for f in parsed.explanation.frames] == ["pick up -> pick", "put -> place"]
    first = parsed.explanation.phrases[0]
    assert first.names == ("red_cup",)
    assert "'mug' means cup" in first.why and "colour red" in first.why
    assert "(on red_cup counter)" in first.why
    pronoun = parsed.explanation.phrases[1]
    assert pronoun.text == "it" and pronoun.names == ("red_cup",)


def test_to_json_is_serialisable_and_describe_is_readable(kitchen):
    parsed = parse_command("bring me the red book", kitchen)
    data = json.loads(json.dumps(parsed.to_json()))
    assert data["stages"] == [[{"verb": "bring", "obj": "red_book", "target": None, "relation": None, "any_of": [], "any_target": [], "states": [], "count": 1}]]
    text = parsed.describe()
    assert "stage 1: bring red_book" in text
    assert "red_book" in text and "colour red" in text


def test_exact_name_reason(kitchen):
    parsed = parse_command("wipe the coffee table", kitchen)
    assert parsed.explanation.phrases[0].why.startswith("exact name 'coffee table'")
