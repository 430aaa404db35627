"""A toy shop where customers differ in how they react to the agent's question, for the curiosity plugin."""

import json
import random

RULES = """cuecard: 1
name: toy-curiosity
actions:
  hello: {role: customer, says: hello, examples: [hello, hi there]}
  okay: {role: customer, says: okay, examples: [okay, i see]}
  not_sure: {role: customer, says: not sure really, examples: [not sure really, i do not know]}
  dog: {role: customer, says: pictures of my dog, examples: [pictures of my dog, mostly my dog]}
  light: {role: customer, says: is it light, examples: [is it light, is this one light]}
  bye: {role: customer, says: thanks bye, examples: [thanks bye, thank you bye]}
  hi: {role: agent, says: hello how can i help}
  ask_type: {role: agent, says: what sort of pictures do you take}
  popular: {role: agent, says: this one is popular}
  light_yes: {role: agent, says: yes it is very light}
  goodbye: {role: agent, says: have a nice day}
rules:
  - rule: IF customer hello THEN say hi
    probability: 0.6
    alternatives: {ask_type: 0.25, popular: 0.15}
  - rule: IF customer okay THEN say popular
    probability: 0.7
    alternatives: {ask_type: 0.3}
  - IF customer not_sure THEN say popular
  - IF customer dog THEN say popular
  - IF customer light THEN say light_yes
  - IF customer bye THEN say goodbye
"""


def conversation(engaged: bool, rng: random.Random) -> list[tuple[str, str]]:
    """An engaged customer answers the question; an unengaged one is not sure."""
    answer = rng.choice(["pictures of my dog", "mostly my dog"] if engaged else ["not sure really", "i do not know"])
    turns = [(rng.choice(["hello", "hi there"]), "hello how can i help")]
    if rng.random() < 0.5:
        turns.append((rng.choice(["okay", "i see"]), "what sort of pictures do you take"))
    else:
        turns[0] = (turns[0][0], "what sort of pictures do you take")
    turns.append((answer, "this one is popular"))
    turns.append((rng.choice(["okay", "i see", "is it light"]), "yes it is very light"))
    turns.append((rng.choice(["thanks bye", "thank you bye"]), "have a nice day"))
    return turns


def write_toy(tmp_path, n: int = 120):
    """The rule set and a corpus of ``n`` interactions under ``tmp_path``."""
    rng = random.Random(0)
    rules = tmp_path / "toy.yaml"
    rules.write_text(RULES)
    corpus = tmp_path / "toy.jsonl"
    with open(corpus, "w") as fh:
        for i in range(n):
            engaged = rng.random() < 0.5
            turns = []
            for customer, agent in conversation(engaged, rng):
                turns.append({"speaker": "customer", "text": customer})
                turns.append({"speaker": "agent", "text": agent})
            gold = {"engaged": engaged}
            fh.write(json.dumps({"id": f"toy-{i:03d}", "turns": turns, "gold": gold}) + "\n")
    return rules, corpus
