"""Parse and print rule lines with ``grammars/rule.lark``.

>>> conditions, effects = parse_rule("IF customer how_much, topic london THEN say a_1200")
>>> [(c.kind, c.value) for c in conditions]
[('customer', 'how_much'), ('topic', 'london')]
>>> format_rule(conditions, effects)
'IF customer how_much, topic london THEN say a_1200'
"""

from __future__ import annotations

from functools import lru_cache

from lark import Lark, Token, Transformer, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from .errors import LineProblem, RuleSyntaxError
from .model import Condition, Effect
from .rule_text import NO_TOPIC, RESERVED, format_condition, format_effect, format_rule

__all__ = ["RESERVED", "SYNTAX_MISTAKES", "format_condition", "format_effect", "format_rule", "parse_rule", "parser"]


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
    try:
        tree = parser().parse(line)
    except UnexpectedInput as exc:
        raise RuleSyntaxError(_describe(line, exc)) from None
    conditions, effects = _ToAst(locate).transform(tree)
    return conditions, effects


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
