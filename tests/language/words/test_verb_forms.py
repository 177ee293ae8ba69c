"""The domain's verbs' word forms from lemminflect: inflections, and participles read as state words."""

from cogplan.language.words.verb_forms import domain_word_forms, inflections


def test_inflections_come_from_the_english_lexicon():
    assert {"scrubbed", "scrubbing", "scrubs"} <= set(inflections("scrub"))
    assert "frozen" in inflections("freeze") and "freeze" not in inflections("freeze")


def test_participles_of_a_state_intent_are_its_state_word(kitchen):
    forms = domain_word_forms(kitchen.domain)
    assert forms.state_participles["wiped"] == "cleaned" and forms.state_participles["reheated"] == "heated"
    assert "rinse" in forms.verbs and "rinsed" in forms.inflections


def test_participles_the_domain_or_lexicon_reads_already_are_left(kitchen):
    participles = domain_word_forms(kitchen.domain).state_participles
    assert "cut" not in participles, "a verb of the domain itself"
    assert "washed" not in participles, "a state word already"
    assert "filled" not in participles, "'filled with' says what a vessel holds"
    assert "opened" not in participles, "opening brings about no state an item is asked for in"
