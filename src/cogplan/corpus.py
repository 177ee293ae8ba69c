"""Measuring the language layer on a corpus of commands with the goals (or error) each should give.

A corpus is JSON Lines: ``{"command": ..., "constructs": [...], "goals": [[atom, ...], ...]}``,
``{..., "error": "ambiguous_reference"}`` or, for a question, ``{..., "answer": [fact, ...]}`` (the
facts its answer rests on). ``"before": [line, ...]`` are said first, in the same household: the
habits, names and preferences they tell are known to the command. Goal stages compare in order; atoms within a stage, and an answer's
facts, compare as a set, since their order carries no meaning.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from cogplan.errors import CogplanError, UsageError
from cogplan.goals import intent_to_atoms, intents_to_goals
from cogplan.world import Scene


@dataclass(frozen=True)
class CorpusCase:
    command: str
    constructs: tuple[str, ...]
    goals: tuple[tuple[str, ...], ...] | None
    error: str | None
    answer: tuple[str, ...] | None = None
    before: tuple[str, ...] = ()  # said first: what they tell the household is known to the command


@dataclass(frozen=True)
class CaseResult:
    case: CorpusCase
    passed: bool
    got: str  # the goal stages or error kind the parser gave, as text


@dataclass(frozen=True)
class CorpusReport:
    """How many commands gave the expected result, overall and per construct."""

    path: str
    results: tuple[CaseResult, ...]

    @property
    def accuracy(self) -> float:
        return _share(self.results)

    @property
    def by_construct(self) -> dict[str, tuple[int, int]]:
        """construct -> (passed, total)."""
        counts: dict[str, list[int]] = {}
        for result in self.results:
            for construct in result.case.constructs or ("(none)",):
                passed_total = counts.setdefault(construct, [0, 0])
                passed_total[0] += result.passed
                passed_total[1] += 1
        return {name: (p, t) for name, (p, t) in sorted(counts.items())}

    @property
    def failures(self) -> tuple[CaseResult, ...]:
        return tuple(r for r in self.results if not r.passed)

    def to_json(self) -> dict:
        return {
            "path": self.path,
            "total": len(self.results),
            "passed": sum(r.passed for r in self.results),
            "accuracy": round(self.accuracy, 4),
            "constructs": {
                name: {"passed": p, "total": t, "accuracy": round(p / t, 4)} for name, (p, t) in self.by_construct.items()
            },
            "failures": [
                {"command": r.case.command, "expected": _expected_text(r.case), "got": r.got} for r in self.failures
            ],
        }

    def describe(self) -> str:
        width = max([len(name) for name in self.by_construct] + [len("overall")])
        lines = [f"{self.path}", f"{'construct':<{width}}  passed  total  accuracy"]
        for name, (p, t) in self.by_construct.items():
            lines.append(f"{name:<{width}}  {p:>6}  {t:>5}  {p / t:>8.1%}")
        passed = sum(r.passed for r in self.results)
        lines.append(f"{'overall':<{width}}  {passed:>6}  {len(self.results):>5}  {self.accuracy:>8.1%}")
        for result in self.failures:
            lines.append(f"FAIL {result.case.command!r}: expected {_expected_text(result.case)}, got {result.got}")
        return "\n".join(lines)


def _share(results: tuple[CaseResult, ...]) -> float:
    return sum(r.passed for r in results) / len(results) if results else 0.0


def _expected_text(case: CorpusCase) -> str:
    if case.answer is not None:
        return "an answer resting on " + json.dumps(list(case.answer))
    return f"error {case.error}" if case.error else json.dumps([list(stage) for stage in case.goals or ()])


def read_corpus(path: Path) -> list[CorpusCase]:
    """The cases of a JSON Lines corpus; blank lines and lines starting with # are skipped."""
    cases = []
    for number, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            entry = json.loads(line)
            goals = entry.get("goals")
            cases.append(
                CorpusCase(
                    command=entry["command"],
                    constructs=tuple(entry.get("constructs", ())),
                    goals=tuple(tuple(stage) for stage in goals) if goals is not None else None,
                    error=entry.get("error"),
                    answer=tuple(entry["answer"]) if entry.get("answer") is not None else None,
                    before=tuple(entry.get("before", ())),
                )
            )
        except (json.JSONDecodeError, KeyError, TypeError) as exc:
            raise UsageError(f"{path}:{number}: not a corpus entry ({exc})") from exc
    return cases


def evaluate_case(case: CorpusCase, scene: Scene) -> CaseResult:
    """One command read as a run reads it (every reader, then the passes) against `scene`, and scored."""
    from cogplan.goals import GoalStages
    from cogplan.language import read_command
    from cogplan.language.records.discourse import Preferred

    def goals_of(intent):
        return intent_to_atoms(intent, scene)

    try:
        known: dict = {"habits": (), "places": (), "preferred": ()}
        for line in case.before:  # told first, as a session keeps it
            said = read_command(line, scene, scene.initial_state, goals_of=goals_of, **known)
            told = {"places": tuple(t for t in said.told if not isinstance(t, Preferred)),
                    "preferred": tuple(t for t in said.told if isinstance(t, Preferred))}
            known = {"habits": said.habits, **{key: (*known[key], *told[key]) for key in told}}
        reading = read_command(case.command, scene, scene.initial_state, goals_of=goals_of, **known)
        answer = reading.answer
        if answer is not None or case.answer is not None:
            facts = sorted(answer.facts) if answer is not None else None
            return CaseResult(case, facts == sorted(case.answer or ()) and answer is not None,
                              f"answer {answer.text!r} from {json.dumps(facts)}" if answer else "no answer")
        goals = GoalStages(reading.atoms, scene) if reading.atoms is not None else intents_to_goals(reading.intents, scene)
        stages = goals.as_strings()
    except CogplanError as error:
        return CaseResult(case, case.error == error.kind, f"error {error.kind}: {error.message}")
    expected = [sorted(stage) for stage in case.goals] if case.goals is not None else None
    passed = case.error is None and expected == [sorted(stage) for stage in stages]
    return CaseResult(case, passed, json.dumps(stages))


def evaluate_corpus(path: Path, scene: Scene) -> CorpusReport:
    """Parse every command of the corpus at `path` against `scene` and score the results."""
    return CorpusReport(str(path), tuple(evaluate_case(case, scene) for case in read_corpus(Path(path))))
