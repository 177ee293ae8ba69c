"""Conditions said as goals or questions: "make sure the fridge is closed" is closing it; "check whether the fridge
is open" asks whether it is.

A goal condition ("make sure", "ensure", "see that", "see to it that", "check that") over "X is WORD"
becomes the command of the domain's intent whose goal is WORD's state ("closed" is `(not (open ?object))`,
which `close` reaches), or, over "X is on/in Y", a placing. A question ("check whether", "check if", "see
if", "see whether", "find out if", "find out whether") becomes "is X WORD?", which the question reader
answers from the state.
"""

from __future__ import annotations

import re

from cogplan.world import DomainSpec

_GOAL = re.compile(r"^(?:please\s+)?(?:make\s+sure|ensure|see\s+(?:to\s+it\s+)?that|check\s+that)\s+(?:that\s+)?(.+)$",
                   re.I)
_QUESTION = re.compile(r"^(?:please\s+)?(?:(?:go\s+and\s+|go\s+)?(?:check|see|find\s+out)\s+(?:whether|if))\s+(.+)$", re.I)
# "after using the knife, …", "once you have used it, …", "when you are done with the sponge, …": an order, not an act.
_USED = (r"(?:after\s+(?:using|you(?:'ve|\s+have)?\s+used|you(?:'re|\s+are)\s+(?:done|finished)\s+(?:with|using)|"
         r"finishing\s+with)|once\s+(?:you(?:'ve|\s+have)\s+(?:used|finished\s+(?:with|using))|"
         r"you(?:'re|\s+are)\s+(?:done|finished|through)\s+(?:with|using))|"
         r"when\s+(?:you(?:'re|\s+are)\s+(?:done|finished|through)\s+(?:with|using)|"
         r"you(?:'ve|\s+have)\s+(?:used|finished\s+(?:with|using))))")
_USED_FIRST = re.compile(rf"^(?P<lead>(?:please\s+)?){_USED}\s+(?P<what>[^,;]+?)\s*,\s*(?:please\s+)?(?:then\s+)?(?P<rest>.+)$",
                         re.I)
_USED_AFTER = re.compile(rf"^(?P<rest>.+?)\s*,?\s+{_USED}\s+(?P<what>[^,;]+?)\s*(?P<end>[.!]?)$", re.I)
_PRONOUN = re.compile(r"\b(it|them)\b", re.I)
_IS = re.compile(r"^(.+?)\s+(is|are)\s+(.+)$", re.I)
_RELATION = re.compile(r"^(.+?)\s+(?:is|are)\s+(on|in|inside|on top of)\s+(.+)$", re.I)


def read_conditions(text: str, domain: DomainSpec) -> tuple[str, str] | None:
    """(the command the condition asks for, "goal" or "question"), or None when `text` states no condition."""
    said = text.strip().rstrip(".!?")
    question = _QUESTION.match(said)
    if question:
        clause = question.group(1)
        found = _IS.match(clause)
        if found is None:
            return None
        subject, be, rest = found.groups()
        return f"{be} {subject} {rest}?", "question"
    goal = _GOAL.match(said)
    if goal is None:
        return None
    clause = goal.group(1)
    related = _RELATION.match(clause)
    if related:
        subject, relation, holder = related.groups()
        return f"put {subject} {'in' if relation.lower() == 'inside' else relation} {holder}", "goal"
    found = _IS.match(clause)
    if found is None or len(found.group(3).split()) != 1:
        return None
    verb = _verb_reaching(found.group(3).lower(), domain)
    return (f"{verb} {found.group(1)}", "goal") if verb else None


def drop_used_clause(text: str) -> str | None:
    """`text` without the clause saying the instruction comes after the robot used a thing ("after using the
    knife, put it in the drawer" is "put the knife in the drawer"), or None when it has none. The thing
    takes the place of the first "it" or "them" after it; a clause with "to" ("after using the sponge to
    wipe the table") names an act, and is left to the passes."""
    sentences = re.split(r"(?<=[.!?])\s+", text.strip())
    changed = False
    for k, sentence in enumerate(sentences):
        first = _USED_FIRST.match(sentence)
        if first and " to " not in f" {first.group('what')} ":
            what, rest = first.group("what"), first.group("rest")
            sentences[k] = first.group("lead") + (_PRONOUN.sub(what, rest, count=1) if not _PRONOUN.fullmatch(what) else rest)
            changed = True
            continue
        after = _USED_AFTER.match(sentence)
        if after and " to " not in f" {after.group('what')} ":
            sentences[k] = after.group("rest") + after.group("end")
            changed = True
    return " ".join(sentences) if changed else None


def _verb_reaching(word: str, domain: DomainSpec) -> str | None:
    """The first word of the domain's intent whose goal is the state `word` names, if one is."""
    template = domain.conditions.get(word) or domain.states.get(word)
    if template is None:
        return None
    wanted = _shape(template)
    for intent in domain.intents.values():
        if any(len(goal.atoms) == 1 and _shape(goal.atoms[0]) == wanted for goal in intent.goals) and intent.words:
            return " ".join(intent.words[0])
    return None


def _shape(atom: str) -> str:
    """An atom's text with its variables' names left out: `(not (open ?o))` and `(not (open ?object))` alike."""
    return re.sub(r"\?\w+", "?", " ".join(atom.split()))
