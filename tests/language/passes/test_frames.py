"""The frame pass: a group's words split into object and destination, the split that grounds best winning."""


def test_the_split_whose_destination_takes_the_object_wins(read_clauses):
    (reading,), _ = read_clauses("put the red cup on the counter in the sink")
    (args,) = reading.read
    assert args.obj.names == ("red_cup",) and args.target.names == ("sink",)
    assert "counter" in args.obj.phrase  # "on the counter" said which cup


def test_take_with_a_place_that_holds_nothing_carries_then_goes(read_clauses):
    (reading,), _ = read_clauses("take the apple to the kitchen")
    assert [str(i) for i in reading.intents] == ["pick apple", "go to kitchen"]


def test_for_me_after_a_fetching_verb_names_a_recipient(read_clauses, kitchen):
    assert "fetch" in kitchen.domain.verbs("fetching")
    (reading,), _ = read_clauses("fetch the ball for me")
    assert [str(i) for i in reading.intents] == ["bring ball"]
    (reading,), _ = read_clauses("pick up the ball for me")  # after other verbs it is politeness
    assert [str(i) for i in reading.intents] == ["pick ball"]
