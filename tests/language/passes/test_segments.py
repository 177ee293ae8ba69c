"""Splitting a command's words into segments: a verb and the words after it, split at join words and new verbs."""

from cogplan.language.passes.normalise import annotate_command
from cogplan.language.passes.segments import segments_of


def _segments(text, scene):
    return [(s.marker, " ".join(w.text for w in s.verb_words), " ".join(w.text for w in s.args))
            for s in segments_of(annotate_command(text, scene))]


def test_a_particle_ending_the_segment_completes_its_verb(kitchen):
    assert _segments("turn the lamp on", kitchen) == [("start", "turn on", "the lamp")]


def test_sequence_words_and_fillers_split_and_vanish(kitchen):
    assert _segments("please pick up the apple and then put it in the sink", kitchen) == [
        ("start", "pick up", "the apple"), ("then", "put", "it in the sink")]


def test_a_slip_for_an_article_is_no_join(kitchen):
    assert _segments("slice and apple", kitchen) == [("start", "slice", "apple")]


def test_a_passive_clause_opened_by_once_acts_on_its_subject_first(kitchen):
    assert _segments("once the apple is chilled, put it on the table", kitchen) == [
        ("after", "chilled", "the apple"), ("and", "put", "it on the table")]
    assert _segments("after the red cup has been rinsed, put it in the sink", kitchen)[0] == (
        "after", "rinsed", "the red cup")
    assert _segments("put the apple in the bowl once it is rinsed", kitchen) == [
        ("start", "put", "the apple in the bowl"), ("after", "rinsed", "it")]
