"""The domain declaration: read from domain.toml beside the PDDL, checked, and the type hierarchy from the PDDL."""

import pytest

from cogplan.errors import UsageError
from cogplan.world.domain import load_domain, pddl_type_parents

from paths import PROJECT_ROOT

HOUSEHOLD = PROJECT_ROOT / "domains" / "household" / "domain.pddl"


def test_type_parents_come_from_the_pddl_types_block():
    parents = pddl_type_parents("(define (domain d) (:types a b - c c - object ; note\n d))")
    assert parents == {"a": "c", "b": "c", "c": "object", "d": "object"}


def test_household_declaration_covers_every_pddl_action():
    domain = load_domain(HOUSEHOLD)
    text = HOUSEHOLD.read_text()
    import re

    actions = set(re.findall(r"\(:action\s+([\w-]+)", text))
    assert actions == set(domain.actions)
    assert domain.recovers("pick") and not domain.recovers("navigate")
    assert domain.skill_for("find-inside") == "find"


def test_every_changing_predicate_has_a_way_to_be_perceived():
    domain = load_domain(HOUSEHOLD)
    import re

    predicates = set(re.findall(r"^\s+\(([\w-]+)[ )]", HOUSEHOLD.read_text().split("(:predicates")[1].split("(:action")[0], re.M))
    assert predicates - set(domain.static) == set(domain.perception)


def test_intent_templates_name_declared_types():
    domain = load_domain(HOUSEHOLD)
    place = domain.intents["place"]
    assert place.kind == "put" and "vessel" in place.target_types
    assert [t.when for t in place.goals] == [{"target": "surface"}, {"target": "container"}, {"target": "vessel"}]
    assert domain.is_a("vessel", "item") and domain.phrase("vessel") == "a graspable vessel"
    assert domain.phrase("surface") == "a piece of furniture"


def write_domain(folder, toml):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "domain.pddl").write_text("(define (domain d) (:types box - object) (:predicates (p ?b - box)))")
    (folder / "domain.toml").write_text(toml)
    return folder / "domain.pddl"


def test_a_missing_declaration_is_named(tmp_path):
    pddl = tmp_path / "domain.pddl"
    pddl.write_text("(define (domain d))")
    with pytest.raises(UsageError, match="domain.toml is missing"):
        load_domain(pddl)


@pytest.mark.parametrize("toml, fragment", [
    ('[intents.x]\nkind = "dance"\n', "kind 'dance'"),
    ('[intents.x]\nkind = "act"\nobject = ["crate"]\n', "type 'crate'"),
    ('[intents.x]\nkind = "act"\nwords = ["lift"]\n[intents.y]\nkind = "act"\nwords = ["lift"]\n', "'lift' name both"),
    ('[intents.x\n', "cannot read"),
    ('[intents.x]\nkind = "act"\nwords = ["lift"]\n[verbs]\nreturning = ["replace"]\n', "no intent's words begin with"),
])
def test_a_malformed_declaration_says_what_is_wrong(tmp_path, toml, fragment):
    with pytest.raises(UsageError, match=fragment):
        load_domain(write_domain(tmp_path / "d", toml))


def test_a_requirement_on_a_named_place_is_checked_and_on_a_missing_one_is_not(kitchen):
    from cogplan.errors import InvalidGoal
    from cogplan.goals import intent_to_atoms
    from cogplan.language.intent import Intent

    assert [str(a) for a in intent_to_atoms(Intent("heat", "tomato", "microwave", "in"), kitchen)] == ["(hot tomato)"]
    assert [str(a) for a in intent_to_atoms(Intent("heat", "tomato"), kitchen)] == ["(hot tomato)"]
    with pytest.raises(InvalidGoal, match="cannot be heated in the fridge"):
        intent_to_atoms(Intent("heat", "tomato", "fridge", "in"), kitchen)
