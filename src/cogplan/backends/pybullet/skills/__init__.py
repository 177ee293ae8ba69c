"""The skills behind the domain's actions, one module per skill or closely related pair.

Each module registers its programs with `@skill(name)` (see `registry.py`); the backend imports
every module here before it builds a world and runs the skill the domain's [actions] table names.
A skill does its own local approach: it drives the base to a stance at the furniture it works at,
acts, and judges success from the physics.
"""
