"""The command corpus: accuracy overall and per construct, and the report's forms."""

import json
from pathlib import Path

from goal_layer import parse_command

from cogplan.bench.parsing import benchmark_parsing, sample_commands
from cogplan.corpus import evaluate_corpus, read_corpus

CORPUS = Path(__file__).resolve().parent / "data" / "commands.jsonl"


def test_corpus_is_large_and_varied():
    cases = read_corpus(CORPUS)
    assert len(cases) >= 1100
    assert sum(1 for case in cases if case.error) >= 25
    assert {case.error for case in cases if case.error} == {"unparseable", "unknown_object", "ambiguous_reference", "invalid_goal"}
    constructs = {c for case in cases for c in case.constructs}
    for construct in ("politeness", "verb_synonym", "coordination", "order", "gapping", "pronoun",
                      "attribute", "synonym", "relation", "location", "exact_name", "plural", "case_punct",
                      "heat", "chill", "wash", "slice", "switch", "go_furniture", "indefinite", "bring_two", "floor"):
        assert construct in constructs


def test_every_corpus_command_gives_its_expected_result(kitchen):
    report = evaluate_corpus(CORPUS, kitchen)
    failures = "\n".join(f"{r.case.command!r}: got {r.got}" for r in report.failures)
    assert report.accuracy == 1.0, failures


def test_report_json_and_table(kitchen, tmp_path):
    corpus = tmp_path / "two.jsonl"
    corpus.write_text(
        '{"command": "open the drawer", "constructs": ["seed"], "goals": [["(open drawer)"]]}\n'
        '{"command": "pick up the cup", "constructs": ["seed"], "goals": [["(holding red_cup)"]]}\n'
    )
    report = evaluate_corpus(corpus, kitchen)
    data = json.loads(json.dumps(report.to_json()))
    assert data["total"] == 2 and data["passed"] == 1
    assert data["constructs"]["seed"] == {"passed": 1, "total": 2, "accuracy": 0.5}
    assert data["failures"][0]["got"].startswith("error ambiguous_reference")
    assert "overall" in report.describe() and "50.0%" in report.describe()


def test_the_parsing_benchmark_times_each_command_after_loading(kitchen):
    # How fast is for `cogplan bench` to say (BENCHMARKS.md); a test on a shared machine checks what it reports.
    timing = benchmark_parsing(kitchen, ["Pick up the red cup and place it on the table", "pick up the cup"], repeats=5)
    assert timing["commands"] == 2 and timing["repeats"] == 5
    assert 0 < timing["median_ms"] <= timing["p90_ms"]


def test_the_default_benchmark_is_made_from_the_domains_intents(kitchen):
    commands = sample_commands(kitchen)
    intents = [name for name, intent in kitchen.domain.intents.items() if intent.words]
    assert len(commands) == 2 * len(intents) - 1
    assert "slice the apple" in commands and "turn on the microwave" in commands
    for command in commands:
        parse_command(command, kitchen)


FRESH = [("sets_kitchen.jsonl", "kitchen"), ("sets_home40.jsonl", "scenes/home-40-seed3.toml"),
         ("sets_home60.jsonl", "scenes/home-60-seed8.toml")]


def test_the_fresh_corpora_hold_a_hundred_commands_in_the_kitchen_and_two_generated_homes():
    cases = [case for name, _ in FRESH for case in read_corpus(CORPUS.parent / name)]
    assert len(cases) >= 100
    constructs = {c for case in cases for c in case.constructs}
    assert {"set", "clearing", "rest", "category", "purpose", "example", "condition", "look", "order", "correction",
            "answer", "empty", "constraint", "naming", "named place", "preference", "preferred"} <= constructs


def test_a_cases_before_lines_tell_the_household_what_the_command_then_uses(kitchen, tmp_path):
    corpus = tmp_path / "told.jsonl"
    corpus.write_text('{"command": "put the pen on the comfy spot", "before": ["call the sofa the comfy spot"], '
                      '"goals": [["(on pen sofa)"]]}\n'
                      '{"command": "put the pen on the comfy spot", "goals": [["(on pen sofa)"]]}\n')
    told, untold = evaluate_corpus(corpus, kitchen).results
    assert told.passed and told.case.before == ("call the sofa the comfy spot",)
    assert not untold.passed and "unknown_object" in untold.got


def test_nineteen_in_twenty_fresh_commands_give_what_a_careful_person_means():
    from cogplan.world import load_scene

    results = []
    for name, scene in FRESH:
        where = load_scene(scene if scene == "kitchen" else CORPUS.parent / scene)
        results += evaluate_corpus(CORPUS.parent / name, where).results
    misses = [r for r in results if not r.passed]
    share = 1 - len(misses) / len(results)
    assert share >= 0.95, "\n".join(f"{r.case.command!r}: got {r.got}" for r in misses)
