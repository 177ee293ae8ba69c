"""Sharing across coordination: groups share what they leave out."""


def test_coordinated_objects_share_the_last_destination(read_clauses):
    (reading,), _ = read_clauses("put the red cup and the blue cup in the sink")
    assert [a.target for a in reading.read][0] is None
    assert [a.target.names for a in reading.shared] == [("sink",), ("sink",)]


def test_a_repeated_verb_takes_the_last_object(read_clauses):
    readings, context = read_clauses("put the apple on the table and then on the counter")
    assert [str(i) for r in readings for i in r.intents] == ["place apple on table", "place apple on counter"]
    assert context.last_object.names == ("apple",)


def test_coordinated_objects_are_one_group_for_a_later_them(read_clauses):
    _, context = read_clauses("pick up the red book and the blue book")
    assert context.mentions[-1].names == ("red_book", "blue_book") and context.mentions[-1].plural
