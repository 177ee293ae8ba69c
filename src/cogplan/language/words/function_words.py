"""The English the language layer knows whatever the domain: fillers, connectors, determiners, prepositions.

Verbs and what they mean come from the domain's declaration (see senses.py); the words here
are about English, not about any domain.
"""

from __future__ import annotations

# Kinds of verb (see senses.py) that a dative turns into giving: "get me the apple".
DATIVE_KINDS = frozenset({"take", "carry", "give"})

# Whole phrases that carry no meaning for the robot, removed before parsing.
FILLER_PHRASES: tuple[tuple[str, ...], ...] = tuple(
    tuple(phrase.split())
    for phrase in (
        "please", "pls", "kindly", "hey robot", "hey", "hi", "hello", "ok", "okay", "robot",
        "could you", "can you", "would you", "will you", "could you please", "would you mind",
        "would you be so kind as to", "do you mind", "i want you to", "i would like you to",
        "i 'd like you to", "i need you to", "you need to", "you should", "you must", "i want to",
        "go ahead and", "try to", "make sure to", "be sure to", "let 's", "lets", "now", "just",
        "also", "quickly", "carefully", "gently", "slowly", "immediately", "right away", "again",
        "thank you", "thanks", "as well", "too", "now please", "if you can",
        "if you could", "if possible", "yourself", "so", "well", "um", "uh", "hmm", "erm", "oh", "alright",
        "all right", "i guess", "i think", "maybe", "actually", "right now", "real quick", "at once",
        "when you get a chance", "when you can", "dear", "buddy",
        "would it be possible to", "would it be possible for you to", "is it possible to",
        "is it possible for you to", "do me a favour and", "do me a favor and",
        "the robot should", "the robot needs to", "the robot must", "this time", "in order to",
        "robot should", "robot must", "robot needs to", "robot will", "how to", "you will", "you have to",
        "we need to", "need to", "have to",
    )
)

# Words that join clauses; the value says how the next clause is ordered.
SEQUENCE_WORDS = {
    "then": "then", "next": "then", "afterwards": "then", "afterward": "then", "finally": "then",
    "lastly": "then", "later": "then", "subsequently": "then", "thereafter": "then",
    "second": "then", "secondly": "then", "third": "then", "thirdly": "then",
    "first": "first", "firstly": "first",
    "after": "after", "once": "after", "when": "after",
    "before": "before",
    "while": "while", "whilst": "while",  # "turn on the lamp while holding the book": one stage
}
# Two-word sequence markers: "after that" is "then", "before that" puts the clause first.
SEQUENCE_PHRASES = {
    ("after", "that"): "then", ("after", "this"): "then", ("after", "which"): "then",
    ("and", "then"): "then", ("and", "next"): "then", ("and", "finally"): "then", ("followed", "by"): "then",
    ("before", "that"): "first", ("before", "this"): "first",
    ("but", "first"): "first", ("first", "of", "all"): "first",
    ("as", "you"): "while", ("at", "the", "same", "time", "as"): "while",
    ("as", "well", "as"): "and",  # "heat a cup, as well as place it on the counter"
    ("start", "by"): "first", ("begin", "by"): "first", ("finish", "by"): "then", ("end", "by"): "then",
}
JOIN_WORDS = frozenset({"and", ",", ";", ":", "plus", "but", "&"})
SENTENCE_ENDS = frozenset({".", "!", "?", ";"})
# Words between "after"/"when" and the clause verb: "after you have picked up the cup".
# Auxiliaries after a pronoun opening a passive clause: "after it is cut", "once it has been rinsed".
PASSIVE_AUXILIARIES = frozenset({"is", "are", "was", "were", "has", "have", "'s", "gets", "get"})
SUBORDINATE_SUBJECT = frozenset({"you", "you've", "'ve", "have", "are", "'re", "'ve", "'re", "finish", "done", "finished", "been"})

DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your", "our",
                         "some", "any", "either", "of"})
# Determiners that pick out one thing the hearer can tell: "the knife" (a bare "put knife in mug" says not).
DEFINITE_DETERMINERS = frozenset({"the", "this", "that", "my", "your", "our"})
# Determiners that let any fitting object do: "put a cup in the sink" (with a singular noun).
INDEFINITE_DETERMINERS = frozenset({"a", "an", "any", "some", "either"})
# Words that stand for any one fitting object: "bring me something red".
INDEFINITE_PRONOUNS = frozenset({"something", "anything"})
# Phrases that pick any one of a plural: "grab one of the cups", "either of the books".
CHOICE_PHRASES = frozenset({("one", "of"), ("any", "of"), ("either", "of")})
# Words before a singular noun that ask for any one: "place one tissue box on the plate".
SINGLE_WORDS = frozenset({"one", "1", "single"})
QUANTIFIERS = frozenset({"both", "all", "every", "each", "two", "three", "four", "several", "2", "3", "4"})
# Quantifiers that say how many: "put two apples in the sink" is any two of them, "both remotes" two of three.
COUNTS = {"two": 2, "both": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}
# Words that pair coordinated phrases and count nothing: "both the table and the counter".
CORRELATIVES = frozenset({"both"})
PRONOUNS_SINGULAR = frozenset({"it", "this", "that"})
PRONOUNS_PLURAL = frozenset({"them", "they", "these", "those", "both"})
PLACE_PRONOUNS = frozenset({"there"})
HERE_WORDS = frozenset({"here"})
RECIPIENT_WORDS = frozenset({"me", "us"})

# Prepositions introducing where something goes; value is the relation it asks for.
TARGET_PREPOSITIONS = {
    ("on", "top", "of"): "on", ("on", "to"): "on", ("in", "to"): "in", ("inside", "of"): "in",
    ("onto",): "on", ("on",): "on", ("upon",): "on", ("into",): "in", ("in",): "in",
    ("inside",): "in", ("to",): None, ("at",): None, ("towards",): None, ("toward",): None,
    ("over", "to"): None, ("back", "to"): None, ("back", "on"): "on", ("back", "in"): "in",
    ("back", "into"): "in", ("over",): None, ("for",): None, ("within",): "in",
    ("next", "to"): "beside", ("beside",): "beside",  # where the object named is: "next to the bowl"
    # where its scene says things put under it go: "under the coffee maker" (on its tray), "under the sink"
    ("under",): "under", ("underneath",): "under", ("beneath",): "under", ("below",): "under",
    **{tuple(words.split()): "beside" for words in (  # where it is too: "behind the laptop", "left of the cup"
        "behind", "in front of", "left of", "right of", "to the left of", "to the right of", "on the left of",
        "on the right of", "to the side of", "by", "near",
        "close to", "alongside", "beside of", "against", "in line with", "perpendicular to", "parallel to",
        "between", "in between", "on either side of", "to either side of", "either side of", "on both sides of",
        "on opposite sides of", "to opposite sides of")},
    # a side of one piece of furniture is on it: "on the right side of the couch"
    **{tuple(words.split()): "on" for words in (
        "on the left side of", "on the right side of", "on the left hand side of", "on the right hand side of",
        "on the far side of", "on the near side of", "on the back of", "on the front of", "on the edge of")},
}
# Spatial words no fact of the state tests ("the cabinet under the sink", "the counter left of the
# stove"): a relation that holds what it stands beside, or shares its place; a place it fits not is left out.
SIDE_PREPOSITIONS = {tuple(words.split()): "near" for words in (
    "under", "underneath", "beneath", "below", "above", "behind", "in front of", "left of", "right of",
    "to the left of", "to the right of", "on the left of", "on the right of", "on the left side of",
    "on the right side of", "to the side of", "across from", "opposite", "opposite of", "against", "close to",
    "alongside", "nearest", "closest to", "nearest to", "by the side of", "at the back of", "at the front of",
    "to the left", "to the right", "on the left", "on the right", "between", "in between", "across",
    *(f"to the {height} {side}{of}" for height in ("top", "bottom", "upper", "lower") for side in ("left", "right")
      for of in (" of", "")))}
# Prepositions that narrow a noun phrase by where its object is: "the cup on the table".
RELATION_PREPOSITIONS = {
    ("on", "top", "of"): "on", ("on",): "on", ("upon",): "on", ("in",): "in", ("inside", "of"): "in",
    ("inside",): "in", ("within",): "in", ("from",): "at", ("off", "of"): "at", ("off",): "at",
    ("out", "of"): "in", ("at",): "at", ("by",): "near", ("near",): "near", ("next", "to"): "near",
    ("beside",): "near", ("from", "inside"): "in", ("from", "on"): "on", ("from", "in"): "in",
    **SIDE_PREPOSITIONS,
}
# Words between a noun and its relation: "the cup that is on the table", "the book lying on".
RELATIVE_WORDS = frozenset({"that", "which", "who", "is", "are", "'s", "sitting", "lying", "located",
                            "currently", "sits", "lies", "standing", "placed", "kept", "stored",
                            "right", "now", "over", "there", "found", "left", "stands", "resting"})
# A copula ending an embedded question: "find out where the ball is".
TRAILING_COPULAS = frozenset({"is", "are", "was", "were"})
# Particles that may trail the object of a phrasal verb: "pick it up", "wipe it down".
PARTICLES = frozenset({"up", "down", "away", "off", "out", "back", "over", "around", "again",
                       "too", "as", "well", "now", "please"})
# Particles of two-word verbs that may come after the object: "turn the lamp on", "switch it off".
SEPARABLE_PARTICLES = frozenset({"on", "off", "up", "down", "out", "over", "away", "back"})
INSTRUMENT_PREPOSITIONS = frozenset({"with", "using"})
# Phrases after a noun phrase that say what its object is for, not which it is: "a mug for coffee".
PURPOSE_WORDS = frozenset({("for",), ("to", "be"), ("so", "that"), ("in", "order", "to")})
# Words after a vessel that name what is in it: "a mug with a fork in it", "a bowl containing an apple".
CONTENT_WORDS = frozenset({"with", "holding", "containing", "carrying", "having"})
# Words before "with"/"of" and what a vessel holds: "a mug filled with water", "a cup full of water".
CONTENT_STATE_WORDS = frozenset({"filled", "full", "fill", "topped"})
CONTENT_VERBS = frozenset({"has", "have", "holds", "contains", "carries"})  # "a pan that has a spatula in it"
# Prepositions that name where an act verb acts, besides the target ones: "examine the book under the lamp".
NEAR_PREPOSITIONS = frozenset({"under", "underneath", "beneath", "below", "by", "near", "beside"})
# Words for the light a thing gives, to look by: "check the watch in the light of the floor lamp".
LIGHT_WORDS = frozenset({"light", "lamplight", "glow"})
# Words after an instrument saying it is working: "look at it with the lamp on", "by a lit lamp".
WORKING_WORDS = frozenset({"on", "lit", "switched", "turned"})

# Words that may open a noun or prepositional phrase, so a verb-less segment is not a new action.
PHRASE_STARTS = frozenset({"there", "here", "to", "into", "onto", "on", "in", "both", "all", "every", "each", "them", "it", "me"})

# Parts named for the whole: "the fridge door" is the fridge.
PART_NOUNS = frozenset({"door", "doors", "handle", "lid", "top", "surface", "spout"})
# Parts only openable things have: "shut the door" alone means an openable container.
OPENING_PARTS = frozenset({"door", "doors", "lid"})
# A destination preposition left without its object means the place last mentioned: "put it inside".
BARE_DESTINATION_WORDS = frozenset({"there", "here", "inside", "in", "into", "on", "onto"})

# Words for a part of a place no fact tests: "one on the left and one on the right".
SIDE_WORDS = frozenset({"left", "right", "side", "other", "each", "end", "top", "bottom", "middle", "front", "back"})
# Words for one more of a kind named before: "from one table to the other", "to the next".
OTHER_WORDS = frozenset({"other", "next", "different"})

# What says a place is where the object was: "put it in the sink where it came from", "in its original spot".
ORIGIN_CLAUSES = frozenset(tuple(phrase.split()) for phrase in (
    "where it came from", "where they came from", "where it was", "where they were", "where it was before",
    "where you found it", "where you found them", "where it belongs", "where they belong", "where you got it"))
ORIGIN_OWNERS = frozenset({"its", "it", "their"})  # "it 's spot" is "it", "'s", "spot"
ORIGIN_NOUNS = frozenset({"spot", "place", "location", "position", "home"})

COLOURS = frozenset({"red", "blue", "green", "yellow", "orange", "purple", "pink", "black", "white",
                     "brown", "grey", "gray", "silver", "gold", "golden", "violet", "cyan", "magenta"})
# Nouns that fit any graspable object: "the red thing", "everything on the counter".
ANY_ITEM_NOUNS = frozenset({"thing", "object", "item", "stuff", "things", "objects", "items",
                            "everything", "one", "ones", "something", "anything"})

# Prepositions that make a take verb carry its object somewhere: "get the cup to the table".
CARRYING_PREPOSITIONS = {("to",), ("into",), ("onto",), ("towards",), ("toward",), ("over", "to"), ("back", "to"), ("on", "to"), ("in", "to")}
# Prepositions that name who receives the object, after a verb of giving or fetching: "fetch the bowl for me".
RECIPIENT_PREPOSITIONS = {("for",)}
# Words that open where a carried object comes from: "move the book from the shelf to the bed".
SOURCE_WORDS = frozenset({"from", "off"})
# What "with X in ..." ends on when it says what holds X, not where: "with keys on it", "with a plate in hand".
HELD_WORDS = frozenset({"it", "them", "hand", "hands"})
