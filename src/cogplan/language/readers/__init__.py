"""The readers that run before the passes (habits, where habits send things, constraints, questions,
shorthand, the language model), in the order `order.READERS_IN_ORDER` gives, and `read_command`.

These modules import `cogplan.world`, `cogplan.errors` and the rest of `cogplan.language`.
"""
