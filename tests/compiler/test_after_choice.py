"""The product choice of an after rule's answer (compiler.after_choice, ``after_choice="product"``)."""

from collections import Counter, defaultdict

import pytest

from cuecard.compiler.after_choice import product_choices
from cuecard.compiler.params import CompileParams, params_from_options
from cuecard.compiler.replay import ReplyCounts, decide
from cuecard.runtime.errors import ParameterError


def _counts(pairs: dict) -> ReplyCounts:
    """ReplyCounts whose by_previous is ``pairs``: (customer, previous) -> {reply: times}."""
    counts = ReplyCounts()
    counts.by_previous = defaultdict(Counter, {key: Counter(seen) for key, seen in pairs.items()})
    return counts


# after "your account number?" the clerk asks for the PIN, whatever the customer said; a number is usually
# answered by asking for the PIN, and after the account number it was answered once so and once otherwise
BANK = {
    ("a_number", "ask_account"): {"ask_date_of_birth": 1, "ask_pin": 1},
    ("a_number", "ask_pin"): {"report_filed": 6},
    ("a_number", None): {"ask_pin": 9},
    ("a_name", "ask_account"): {"ask_pin": 12},
    ("i_forgot", "ask_account"): {"ask_pin": 8},
    ("i_forgot", "ask_pin"): {"ask_date_of_birth": 7},
}


def test_a_pair_seen_once_is_answered_by_what_both_halves_say():
    params = CompileParams(after_rules=True)
    counts = _counts(BANK)
    assert decide(counts.by_previous[("a_number", "ask_account")], params) is None  # seen once: pruned
    choice = product_choices(counts, params)[("a_number", "ask_account")]
    # what follows "ask_account" (21 times of 22 ask_pin) and answers a number (10 of 17) breaks the tie
    assert choice.action == "ask_pin"
    assert choice.support == 10 + 21 - 1  # the turns it rests on: after the customer action or the previous action
    assert 0 < choice.probability <= 1 and sum(p for _, p in choice.alternatives) + choice.probability <= 1 + 1e-9


def test_a_scoring_plugin_gets_the_rarer_answers_too():
    plain = product_choices(_counts(BANK), CompileParams(min_alternative=0.5))[("a_number", "ask_account")]
    wide = product_choices(_counts(BANK), CompileParams(min_alternative=0.5, plugin_alternatives=3))
    listed = [a for a, _ in wide[("a_number", "ask_account")].alternatives]
    assert plain.alternatives == () and "ask_date_of_birth" in listed and "ask_pin" not in listed


def test_a_pair_seen_often_keeps_its_own_answer():
    pairs = dict(BANK)
    pairs[("a_number", "ask_account")] = {"ask_date_of_birth": 40}
    choice = product_choices(_counts(pairs), CompileParams())[("a_number", "ask_account")]
    assert choice.action == "ask_date_of_birth"


def test_no_choice_at_the_start_never_said_after_the_pair_or_below_the_minimum_support():
    choices = product_choices(_counts(BANK), CompileParams())
    assert all(previous is not None for _, previous in choices)
    odd = dict(BANK)
    odd[("a_number", "ask_account")] = {"ask_date_of_birth": 1}  # the product's ask_pin was never said after it
    assert ("a_number", "ask_account") not in product_choices(_counts(odd), CompileParams())
    rare = product_choices(_counts({("hm", "ask_pin"): {"odd": 1}}), CompileParams(min_support=2))
    assert rare == {}


def test_a_family_counts_as_one_answer_and_says_the_member_said_most():
    pairs = {
        ("where", "hello"): {"sunny_in_detroit": 1, "for_what_location": 1},
        ("where", None): {"sunny_in_detroit": 3, "rain_in_chicago": 3, "for_what_location": 5},
        ("ok", "hello"): {"rain_in_chicago": 2, "snow_in_boston": 2, "for_what_location": 3},
    }
    families = {"sunny_in_detroit": "forecast", "rain_in_chicago": "forecast", "snow_in_boston": "forecast"}
    without = product_choices(_counts(pairs), CompileParams(min_support=1))[("where", "hello")]
    with_families = product_choices(_counts(pairs), CompileParams(), families)[("where", "hello")]
    assert without.action == "for_what_location"  # each forecast outnumbered by the question
    assert with_families.action == "sunny_in_detroit"  # the family's member said after the pair
    # the question, said once after the pair, follows "hello" 4 times of 9: no rule rests on that one turn
    assert ("where", "hello") not in product_choices(_counts(pairs), CompileParams())


def test_a_pair_seen_once_keeps_a_rule_only_where_its_answer_usually_follows_the_previous_action():
    params = CompileParams(after_rules=True)
    assert product_choices(_counts(BANK), params)[("a_number", "ask_account")].action == "ask_pin"  # 21 of 22
    scattered = dict(BANK)  # after ask_account, as often one thing as another
    scattered[("a_name", "ask_account")] = {"ask_pin": 4, "ask_address": 4, "ask_email": 4}
    scattered[("i_forgot", "ask_account")] = {"ask_pin": 2, "ask_address": 3, "ask_email": 3}
    assert ("a_number", "ask_account") not in product_choices(_counts(scattered), params)
    seen_twice = dict(scattered)
    seen_twice[("a_number", "ask_account")] = {"ask_date_of_birth": 1, "ask_pin": 2}
    assert product_choices(_counts(seen_twice), params)[("a_number", "ask_account")].action == "ask_pin"


def test_after_choice_is_validated_and_written_only_when_used():
    assert "after_choice" not in CompileParams().as_dict()  # the defaults' compile is what it was before
    assert params_from_options(after_rules=True, after_choice="product").as_dict()["after_choice"] == "product"
    with pytest.raises(ParameterError, match="after_choice"):
        CompileParams(after_choice="votes")


def _bank_desk(path):
    """A fraud desk: name, account number, PIN, each asked for in turn; a number answers whichever was asked."""
    import json
    import random

    rng = random.Random(1)
    names = ["jane doe", "tom smith", "ann lee", "bob stone", "kim park", "joe ray"]
    with open(path, "w", encoding="utf-8") as fh:
        for i in range(30):
            digits = "".join(rng.choice("0123456789") for _ in range(8))
            said = [
                (rng.choice(["hello", "hi there"]), "hello how can i help"),
                (rng.choice(["i want to report fraud", "someone stole my money"]), "could i get your full name"),
                (rng.choice(names), "can you tell me your account number"),
                (f"it is {digits}", "and your pin please"),
                (f"it is {digits[:4]}", "please describe what happened"),
                (rng.choice(["my card was stolen", "money is missing"]), "your report is submitted"),
                (rng.choice(["thanks bye", "thank you goodbye"]), "goodbye"),
            ]
            turns = [{"speaker": s, "text": t} for pair in said for s, t in zip(("customer", "agent"), pair)]
            fh.write(json.dumps({"id": f"bank-{i}", "turns": turns}) + "\n")
    return str(path)


def test_a_compile_with_the_product_choice_writes_lint_clean_after_rules(tmp_path):
    import subprocess
    import sys

    from cuecard.runtime.interpreter import Interpreter, Session
    from cuecard.runtime.lint import lint_file
    from cuecard.runtime.loader import load

    corpus, out = _bank_desk(tmp_path / "bank.jsonl"), tmp_path / "bank.yaml"
    args = [sys.executable, "-m", "cuecard", "compile", corpus, "-o", str(out), "--after-rules"]
    done = subprocess.run([*args, "--after-choice", "product"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ruleset = load(str(out))
    assert dict(ruleset.compiled)["params"]["after_choice"] == "product"
    after = [r for r in ruleset.rules if r.condition("after")]
    assert after and all(r.support >= 2 and r.evidence for r in after)  # each said after its pair, in the corpus
    assert not [d for d in lint_file(str(out)) if d.severity == "error"]
    session = Session(Interpreter(ruleset, scorers=[]))
    replies = [session.say(t).says for t in ("hello", "i want to report fraud", "ann lee", "it is 55501234")]
    assert replies[-1] == "and your pin please"  # the number answers what was asked last
    bad = subprocess.run([*args, "--after-choice", "votes"], capture_output=True, text=True)
    assert bad.returncode == 2 and "invalid choice: 'votes'" in bad.stderr
