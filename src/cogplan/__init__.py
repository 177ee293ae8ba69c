"""cogplan: plain-English robot commands → PDDL goals → validated plans → behaviour trees → execution."""

__version__ = "0.1.0"
