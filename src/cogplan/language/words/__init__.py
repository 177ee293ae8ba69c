"""Word resources: function words, the domain's verbs and their forms, a scene's words, spelling, scene keys.

These modules import nothing of cogplan but `cogplan.world`, `cogplan.errors` and each other.
"""
