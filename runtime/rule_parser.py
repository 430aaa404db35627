"""Parse and print rule lines with ``grammars/rule.lark``.

>>> conditions, effects = parse_rule("IF customer how_much, topic london THEN say a_1200")
>>> [(c.kind, c.value) for c in conditions]
[('customer', 'how_much'), ('topic', 'london')]
>>> format_rule(conditions, effects)
'IF customer how_much, topic london THEN say a_1200'
"""

from __future__ import annotations

import re
from functools import lru_cache

from lark import Lark, Token, Transformer, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from .errors import LineProblem, RuleSyntaxError
from .model import Condition, Effect
from .rule_text import NO_TOPIC, RESERVED, format_condition, format_effect, format_rule

__all__ = [
    "RESERVED",
    "SYNTAX_MISTAKES",
    "format_condition",
    "format_effect",
    "format_rule",
    "parse_rule",
    "parse_with_grammar",
    "parser",
]


# Friendly messages for common mistakes: (message, bad examples).  lark's
# match_examples finds the example whose parser state matches the error.
SYNTAX_MISTAKES: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("a rule line starts with IF", ("customer hello THEN say hi", "if customer hello THEN say hi", "THEN say hi")),
    ("expected THEN before the effects", ("IF customer hello say hi", "IF customer hello", "IF silence say hi")),
    (
        "THEN needs effects: 'say ACTION' or 'topic TOPIC'",
        (
            "IF customer hello THEN",
            "IF customer hello THEN ,",
            "IF silence THEN",
            "IF customer hello THEN hi",
            "IF customer hello THEN customer hi",
            "IF customer a THEN say b, at c",
        ),
    ),
    ("'say' needs an agent action id", ("IF customer hello THEN say", "IF customer a THEN say , topic b")),
    ("'customer' needs a customer action id", ("IF customer THEN say hi", "IF customer , topic a THEN say b")),
    (
        "'topic' needs a topic id (or 'none')",
        ("IF topic THEN say hi", "IF customer a, topic THEN say b", "IF customer a THEN topic"),
    ),
    ("'at' needs a location", ("IF at THEN say hi", "IF customer a, at THEN say b")),
    ("'after' needs an agent action id", ("IF after THEN say hi", "IF customer a, after THEN say b")),
    ("IF needs a condition", ("IF THEN say hi", "IF , customer a THEN say b")),
    (
        "a condition is 'customer ACTION', 'topic TOPIC', 'at LOCATION', 'after ACTION', "
        "'silence', 'unknown' or 'otherwise'",
        ("IF hello THEN say hi", "IF customer a, hello THEN say hi", "IF say a THEN say b"),
    ),
    (
        "separate conditions and effects with commas",
        ("IF customer a topic b THEN say c", "IF customer a THEN say b topic c"),
    ),
    ("nothing may follow the effects", ("IF customer a THEN say b THEN say c", "IF customer a THEN say b IF")),
)


class _ToAst(Transformer):
    def __init__(self, locate):
        super().__init__()
        self.locate = locate

    def _cond(self, kind, tok: Token | None, where: Token | None = None):
        value = str(tok) if tok is not None else None
        if kind == "topic" and value == NO_TOPIC:
            value = None
        return Condition(kind, value, self.locate(where.column if where is not None else tok.column))

    def customer(self, items):
        return self._cond("customer", items[0])

    def topic(self, items):
        return ("topic", items[0])

    def at(self, items):
        return self._cond("at", items[0])

    def after(self, items):
        return self._cond("after", items[0])

    def say(self, items):
        return Effect("say", str(items[0]), self.locate(items[0].column))

    def conditions(self, items):
        out = []
        for item in items:
            if isinstance(item, tuple):  # 'topic' is the same production in both lists
                item = self._cond("topic", item[1])
            out.append(item)
        return tuple(out)

    def effects(self, items):
        out = []
        for item in items:
            if isinstance(item, tuple):
                tok = item[1]
                value = None if str(tok) == NO_TOPIC else str(tok)
                item = Effect("topic", value, self.locate(tok.column))
            out.append(item)
        return tuple(out)

    def start(self, items):
        return items[0], items[1]


def _keyword_condition(kind):
    def build(self, meta_items):
        return Condition(kind, None, None)

    return build


for _kind in ("silence", "unknown", "otherwise"):
    setattr(_ToAst, _kind, _keyword_condition(_kind))


@lru_cache(maxsize=1)
def parser() -> Lark:
    """The LALR parser of rule lines, built once from the packaged grammar."""
    return Lark.open_from_package("cuecard.grammars", "rule.lark", parser="lalr", propagate_positions=False)


def parse_rule(line: str, locate=lambda column: None):
    """Parse one rule line into (conditions, effects).

    ``locate(column)`` maps a 1-based column of ``line`` to a span in the file.
    Raises :class:`~cuecard.runtime.errors.RuleSyntaxError` when the line does not parse.
    """
    fast = _parse_plain(line, locate)
    return fast if fast is not None else parse_with_grammar(line, locate)


def parse_with_grammar(line: str, locate=lambda column: None):
    """:func:`parse_rule` by the lark grammar alone: the reference the fast reader of well-formed lines matches."""
    try:
        tree = parser().parse(line)
    except UnexpectedInput as exc:
        raise RuleSyntaxError(_describe(line, exc)) from None
    conditions, effects = _ToAst(locate).transform(tree)
    return conditions, effects


# The rule language is regular: a well-formed line is words and commas between spaces and tabs.  Compiled
# rule sets have thousands of lines and lark's parse was a third of their load, so a well-formed line is read
# here in one pass; anything this reader does not take whole goes to lark, which words the error.  A property
# test holds the two to the same result on every line.
_WORD = re.compile(r",|[A-Za-z0-9_][A-Za-z0-9_\-]*")
# what leaves a line of words, commas, spaces and tabs: another character, or a '-' that begins a word
_NOT_WORDS = re.compile(r"[^ \tA-Za-z0-9_\-,]|(?:^|[ \t,])-")
_NAMED = {"customer", "topic", "at", "after"}  # condition keywords followed by a name
_BARE = {"silence", "unknown", "otherwise"}


def _parse_plain(line: str, locate):
    """(conditions, effects) of a well-formed line, exactly as the grammar gives them; None for anything else."""
    if _NOT_WORDS.search(line):
        return None
    words = [(m.group(), m.start() + 1) for m in _WORD.finditer(line)]
    if len(words) < 4 or words[0][0] != "IF":
        return None
    conditions, effects, i, n = [], [], 1, len(words)
    while True:  # conditions: condition ("," condition)*
        if i >= n:
            return None
        word = words[i][0]
        if word in _BARE:
            conditions.append(Condition(word, None, None))
            i += 1
        elif word in _NAMED and i + 1 < n and _is_name(words[i + 1][0]):
            value, column = words[i + 1]
            if word == "topic" and value == NO_TOPIC:
                value = None
            conditions.append(Condition(word, value, locate(column)))
            i += 2
        else:
            return None
        if i < n and words[i][0] == ",":
            i += 1
            continue
        break
    if i >= n or words[i][0] != "THEN":
        return None
    i += 1
    while True:  # effects: effect ("," effect)*
        if i + 1 >= n or words[i][0] not in ("say", "topic") or not _is_name(words[i + 1][0]):
            return None
        (kind, _), (value, column) = words[i], words[i + 1]
        if kind == "topic" and value == NO_TOPIC:
            value = None
        effects.append(Effect(kind, value, locate(column)))
        i += 2
        if i == n:
            return tuple(conditions), tuple(effects)
        if words[i][0] != ",":
            return None
        i += 1


def _is_name(word: str) -> bool:
    return word != "," and word not in RESERVED


def _describe(line: str, exc: UnexpectedInput) -> LineProblem:
    column = getattr(exc, "column", None)
    if not isinstance(column, int) or column < 1:
        column = len(line.rstrip()) + 1
    if isinstance(exc, UnexpectedEOF) or (isinstance(exc, UnexpectedToken) and exc.token.type == "$END"):
        column = len(line.rstrip()) + 1
    if isinstance(exc, UnexpectedCharacters) and not _is_name_char(line, exc.pos_in_stream):
        return LineProblem(column, _generic_message(line, exc))
    try:
        label = exc.match_examples(parser().parse, dict(SYNTAX_MISTAKES), use_accepts=True)
    except Exception:  # match_examples re-parses; never let the helper hide the real error
        label = None
    if label is None:
        label = _generic_message(line, exc)
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        word = str(exc.token)
        if word in RESERVED and word not in ("IF", "THEN") and label.startswith("'"):
            label += f" ({word!r} is a reserved word)"
    return LineProblem(column, label)


def _is_name_char(line: str, pos: int) -> bool:
    return 0 <= pos < len(line) and (line[pos].isalnum() or line[pos] in "_-")


def _generic_message(line: str, exc: UnexpectedInput) -> str:
    if isinstance(exc, UnexpectedCharacters):
        char = line[exc.pos_in_stream] if 0 <= exc.pos_in_stream < len(line) else "?"
        return f"unexpected character {char!r}: ids use letters, digits, '_' and '-'"
    if isinstance(exc, UnexpectedToken):
        if exc.token.type == "$END":
            return "the rule line ends too early"
        return f"unexpected {str(exc.token)!r}"
    return "the rule line ends too early"
