"""Vessels and their contents: what a vessel is said to hold goes in it."""


def test_a_vessel_with_something_in_it_is_the_vessel_and_its_contents(read_clauses):
    (reading,), _ = read_clauses("put the bowl with the apple in it on the table")
    (args,) = reading.read
    assert args.obj.names == ("bowl",) and args.contents.names == ("apple",) and args.contents_relation == "in"
    assert {str(i) for i in reading.intents} == {"place apple in bowl", "place bowl on table"}


def test_a_thing_named_with_an_ordinary_object_is_not_put_in_it(read_clauses):
    (reading,), _ = read_clauses("put the apple and the ball on the table")
    assert all(a.contents is None for a in reading.shared)
    assert {str(i) for i in reading.intents} == {"place apple on table", "place ball on table"}
