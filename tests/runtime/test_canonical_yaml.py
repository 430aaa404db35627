"""The reader of the writer's layout gives what reading the parser's events gives, or declines."""

import glob
import os
import random

import pytest
from helpers import ROOT, fixture

from cuecard.runtime import yamlsource
from cuecard.runtime.canonical_yaml import read_canonical
from cuecard.runtime.model import Action, Condition, Effect, Rule, RuleSet, Topic
from cuecard.runtime.writer import dump

FILES = sorted(
    glob.glob(fixture("*", "*.yaml"))
    + glob.glob(f"{ROOT}/rules/*.yaml")
    + glob.glob(f"{ROOT}/rules/*/*.yaml")
    + glob.glob(f"{ROOT}/examples/*/*.yaml")
)

# strings a writer must quote, or may write plain though they look like something else
AWKWARD = (
    "no|no way|yes please|On|on the left|off|null|Null|~|~ tilde|true|12|1 2|-3.5|.inf|.5 of it|-3 days|0x1f|"
    "1_000|<< x|= sign|2001-12-14|2001-12-14 21:59:43.10 -5|n|'no'|\"yes\"|tell me more|a: b|a :b|a:b|ends with:|"
    '# hash|a #b|a#b|- dash|-dash|? q|[x]|{y}|x, y|&anchor|*star|!tag|%percent|@at|`tick|it\'s|say "hi"|'
    "back\\slash|café crème|naïve ü|日本語|  padded  |trailing |x|:|#|-|'|\"|it''s||okay|yes|5"
).split("|")


def _observed(doc) -> tuple:
    """Everything a loader may read from a document: data, diagnostics, and every node's marks and style."""

    def marks(node):
        style = getattr(node, "style", None) or None  # libyaml says "" for plain
        return node.start_mark.index, node.start_mark.line, node.start_mark.column, style

    items = {path + (i,): node for path, nodes in doc.items.items() for i, node in enumerate(nodes) if node}
    every = doc.nodes | items
    scalars = {path: doc.scalar(path) for path in every if not isinstance(_at(doc.data, path), (dict, list))}
    return (
        doc.data,
        doc.fatal,
        [(d.span, d.code, d.message) for d in doc.diagnostics],
        {path: marks(node) for path, node in (doc.nodes | items).items()},
        {path: marks(node) for path, node in doc.key_nodes.items()},
        {path: len(nodes) for path, nodes in doc.items.items()},
        scalars,
    )


def _at(data, path):
    for step in path:
        data = data[step]
    return data


def _events(text: str, path: str = "x.yaml"):
    return yamlsource.read_yaml(path, text, layout=False)


def _ruleset(strings) -> RuleSet:
    strings = [s for s in strings if s]
    actions = [
        Action("hello", "customer", strings[0], tuple(strings)),
        Action("yes", "customer", "yes", tuple(reversed(strings))),  # an id the resolver would make a bool
        Action("3008", "agent", strings[-1], tuple(strings[::2])),
        Action("bye-at-door", "agent", "", ()),
    ]
    rules = (
        Rule((Condition("customer", "hello"),), (Effect("say", "3008"),)),
        Rule(
            (Condition("customer", "yes"), Condition("topic", "shop")),
            (Effect("say", "bye-at-door"),),
            support=3,
            probability=0.25,
            alternatives=(("3008", 0.125),),
            source="compiled",
            evidence=tuple(strings[:5]),
        ),
    )
    topics = (Topic("shop", ("hello",), ("hello",), words=("café", "yes")),)
    return RuleSet(name="awkward", description=strings[3], actions=tuple(actions), topics=topics, rules=rules)


@pytest.mark.parametrize("path", FILES, ids=lambda p: os.path.relpath(p, ROOT))
def test_every_committed_file_reads_as_its_events_do(path):
    text = open(path, encoding="utf-8").read()
    doc = read_canonical(path, text)
    if doc is not None:
        assert _observed(doc) == _observed(_events(text, path))


def test_the_writers_output_is_read_without_the_events():
    """What `cuecard compile` writes, with every kind of string the writer quotes or not, takes the short way."""
    for shift in range(len(AWKWARD)):
        text = dump(_ruleset(AWKWARD[shift:] + AWKWARD[:shift]))
        doc = read_canonical("x.yaml", text)
        assert doc is not None, text
        assert _observed(doc) == _observed(_events(text))


def test_committed_compiled_rule_sets_take_the_short_way():
    for path in glob.glob(f"{ROOT}/rules/compiled/*.yaml"):
        if not path.endswith((".tests.yaml", ".memory.yaml", ".curiosity.yaml")):
            assert read_canonical(path, open(path, encoding="utf-8").read()) is not None, path


@pytest.mark.parametrize(
    "text",
    [
        "a: 1\na: 2\n",  # a duplicate key: the event reader reports it
        "a: [1, [2]]\n",  # a one-line flow collection is read only when it holds plain words (evidence, alternatives)
        "a: {b: {c: 1}}\n",
        "a: [x, 'y']\n",
        "a: [x,y]\n",
        "a: [x, y\n",
        "a: {b: 1, b: 2}\n",
        "a: |\n  text\n",
        "a: long\n  continued\n",
        "a:\n  - x\n   - y\n",
        "a:\n- x\n",  # a sequence not indented under its key
        "a:\nb: 1\n",  # an empty value
        "a: &x 1\nb: *x\n",
        "a: !!str 1\n",
        "a: 'open\n  quote'\n",
        'a: "esc\\tape"\n',
        "a: x # comment\n",
        "a:\tx\n",
        "---\na: 1\n",
        "- a\n- b\n",
        "<<: {a: 1}\n",
        "a: <<\n",
        "",
        "# only a comment\n",
    ],
)
def test_what_leaves_the_layout_is_declined(text):
    assert read_canonical("x.yaml", text) is None


@pytest.mark.parametrize("text", ["a: [x, y#2, 3]\n", "a: {b: 0.25, c: 1.0e-05}\nd: 1\n", "r:\n  - e: [p#1]\n"])
def test_one_line_flow_collections_of_words_read_as_their_events_do(text):
    doc = read_canonical("x.yaml", text)
    assert doc is not None
    assert _observed(doc) == _observed(_events(text))


def test_damaged_copies_are_declined_or_read_as_their_events_are():
    """Characters inserted, deleted or swapped anywhere: the short way never reads a file differently."""
    base = dump(_ruleset(AWKWARD))
    rng = random.Random(0)
    alphabet = " \n\t:#-'\"&*![]{}|>%@`x0ü"
    accepted = 0
    for _ in range(600):
        text = base
        for _ in range(rng.randint(1, 3)):
            at = rng.randrange(len(text))
            move = rng.randrange(3)
            if move == 0:
                text = text[:at] + rng.choice(alphabet) + text[at:]
            elif move == 1:
                text = text[:at] + text[at + 1 :]
            else:
                text = text[:at] + rng.choice(alphabet) + text[at + 1 :]
        doc = read_canonical("x.yaml", text)
        if doc is not None:
            accepted += 1
            assert _observed(doc) == _observed(_events(text)), text
    assert accepted > 100  # most damage keeps the layout (a changed letter): the comparison was made


def test_read_yaml_reads_the_layout_and_falls_back_to_the_events():
    written = dump(_ruleset(AWKWARD))
    assert _observed(yamlsource.read_yaml("x.yaml", written)) == _observed(_events(written))
    duplicate = written.replace("name: awkward\n", "name: awkward\nname: again\n")
    doc = yamlsource.read_yaml("x.yaml", duplicate)
    assert [d.code for d in doc.diagnostics] == ["CC105"] and doc.data["name"] == "awkward"
