"""Reading an act verb: where or with what it is done, when that fits the intent's target."""


def test_an_act_keeps_a_place_that_can_do_it_as_its_target(read_clauses):
    (reading,), _ = read_clauses("heat the apple in the microwave")
    (args,) = reading.read
    assert args.obj.names == ("apple",) and args.target.names == ("microwave",)


def test_a_place_that_cannot_do_it_says_which_object(read_clauses):
    (reading,), _ = read_clauses("clean the table in the kitchen")
    (args,) = reading.read
    assert args.target is None and args.obj.names == ("table",)
