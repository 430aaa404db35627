"""A toy shop where the right answer depends only on what the customer said three turns earlier."""

import json
import random

RULES = """cuecard: 1
name: toy-memory
actions:
  hello: {role: customer, says: hello, examples: [hello, hi there]}
  travel: {role: customer, says: i travel a lot, examples: [i travel a lot, i often travel for work]}
  night: {role: customer, says: i shoot at night, examples: [i shoot at night, mostly night pictures]}
  okay: {role: customer, says: okay, examples: [okay, i see]}
  light: {role: customer, says: is it light, examples: [is it light, is this one light]}
  bye: {role: customer, says: thanks bye, examples: [thanks bye, thank you bye]}
  hi: {role: agent, says: hi how can i help}
  noted: {role: agent, says: sure let me show you}
  go_on: {role: agent, says: this one is popular}
  light_travel: {role: agent, says: yes it is light which makes it good for travel}
  light_night: {role: agent, says: yes it is light which makes it good for night shots}
  goodbye: {role: agent, says: have a nice day}
rules:
  - IF customer hello THEN say hi
  - IF customer travel THEN say noted
  - IF customer night THEN say noted
  - IF customer okay THEN say go_on
  - rule: IF customer light THEN say light_travel
    probability: 0.5
    alternatives: {light_night: 0.5}
  - IF customer bye THEN say goodbye
"""

TYPES = {
    "travel": (["i travel a lot", "i often travel for work"], "yes it is light which makes it good for travel"),
    "night": (["i shoot at night", "mostly night pictures"], "yes it is light which makes it good for night shots"),
}


def conversation(kind: str, rng: random.Random) -> list[tuple[str, str]]:
    reveal, answer = TYPES[kind]
    return [
        (rng.choice(["hello", "hi there"]), "hi how can i help"),
        (rng.choice(reveal), "sure let me show you"),
        (rng.choice(["okay", "i see"]), "this one is popular"),
        (rng.choice(["okay", "i see"]), "this one is popular"),
        (rng.choice(["is it light", "is this one light"]), answer),
        (rng.choice(["thanks bye", "thank you bye"]), "have a nice day"),
    ]


def write_toy(tmp_path, n: int = 80):
    """The rule set and a corpus of ``n`` interactions (with gold memory labels) under ``tmp_path``."""
    rng = random.Random(0)
    rules = tmp_path / "toy.yaml"
    rules.write_text(RULES)
    corpus = tmp_path / "toy.jsonl"
    with open(corpus, "w") as fh:
        for i in range(n):
            kind = rng.choice(sorted(TYPES))
            turns = []
            for k, (customer, agent) in enumerate(conversation(kind, rng)):
                memory = [kind] if k >= 1 else []
                turns.append({"speaker": "customer", "text": customer, "gold": {"memory": memory}})
                turns.append({"speaker": "agent", "text": agent, "gold": {"memory": memory}})
            fh.write(json.dumps({"id": f"toy-{i:03d}", "turns": turns}) + "\n")
    return rules, corpus
