"""Grounding a pass's phrases: an act's "it" is the last thing named that the act can be done to."""


def test_an_acts_pronoun_is_the_last_thing_it_can_be_done_to(read_clauses):
    readings, _ = read_clauses("put the tomato in the bowl and slice it")
    assert [str(i) for i in readings[-1].intents] == ["slice tomato"]
