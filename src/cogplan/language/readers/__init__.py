"""The readers that run before the passes (habits, where habits send things, constraints, questions,
shorthand, the language model), in the order `order.READERS_IN_ORDER` gives, and `read_command`.

These modules import `cogplan.world`, `cogplan.errors` and the rest of `cogplan.language`.
"""

# Who can read a command into goals (--nlu): the rules, a language model, or the model for what the rules refuse.
READERS = ("spacy", "llm", "auto")
