"""Load a rule-set file into a :class:`~cuecard.runtime.model.RuleSet`.

Loading runs in passes -- YAML, schema, rule lines, references -- and collects
every problem it can find before giving up, so one run of ``cuecard lint`` shows
them all.  Each problem is a :class:`Diagnostic` at ``path:line:col``; rule-line
errors are mapped from lark's column into the column of the YAML file.

>>> rs = loads('''
... cuecard: 1
... name: tiny
... actions:
...   hello: {role: customer, says: hello, examples: [hi, hello there]}
...   hi_there: {role: agent, says: Hi there!}
... rules:
...   - IF customer hello THEN say hi_there
... ''')
>>> rs.rules[0].says
'hi_there'
"""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass
from itertools import repeat

from .bulk import collector_paused
from .errors import Diagnostic, RuleSetError, RuleSyntaxError, Span
from .model import ROLES, SOURCES, Action, Condition, MatcherSettings, Plugin, Rule, RuleSet, Topic
from .rule_parser import parse_rule
from .schema import validate
from .text import stem_word
from .yamlsource import MAX_BYTES, YamlDocument, decode, read_yaml


@dataclass(frozen=True)
class LoadResult:
    """What a lenient load found: the rule set (None if unusable) and every diagnostic."""

    ruleset: RuleSet | None
    diagnostics: tuple[Diagnostic, ...]
    source: str | None
    document: YamlDocument | None = None


def load(path: str | os.PathLike, *, max_bytes: int = MAX_BYTES) -> RuleSet:
    """Load a rule-set file; raise :class:`RuleSetError` listing every error."""
    # The parsed document is dropped inside the pause, so that what the collector keeps is the rule set alone,
    # not the document's data and positions as well; the rule set lives on (long_lived).
    with collector_paused(long_lived=True):
        return _strict(check_file(path, max_bytes=max_bytes))


def loads(text: str, path: str = "<string>") -> RuleSet:
    """Load a rule set from a string (``path`` names it in errors)."""
    with collector_paused(long_lived=True):
        return _strict(check_text(text, path))


def _strict(result: LoadResult) -> RuleSet:
    errors = [d for d in result.diagnostics if d.severity == "error"]
    if errors or result.ruleset is None:
        raise RuleSetError(errors or list(result.diagnostics), result.source)
    return result.ruleset


def check_file(path: str | os.PathLike, *, max_bytes: int = MAX_BYTES) -> LoadResult:
    """Load leniently: never raises on bad content, returns the diagnostics."""
    name = os.fspath(path)
    try:
        size = os.path.getsize(name)
        if size > max_bytes:
            diag = Diagnostic(Span(name, 1, 1), "CC101", f"file is {size} bytes, over the limit of {max_bytes}")
            return LoadResult(None, (diag,), None)
        with open(name, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as exc:
        return LoadResult(
            None, (Diagnostic(Span(name, 1, 1), "CC101", f"cannot read file: {exc.strerror or exc}"),), None
        )
    text, diags = decode(name, raw, max_bytes)
    if text is None:
        return LoadResult(None, tuple(diags), None)
    return check_text(text, name)


def check_text(text: str, path: str = "<string>") -> LoadResult:
    """Load ``text`` (the contents of ``path``) leniently: the rule set (None if unusable) and every diagnostic."""
    with collector_paused():
        return _check_text(text, path)


def _check_text(text: str, path: str) -> LoadResult:
    doc = read_yaml(path, text)
    diags = list(doc.diagnostics)
    if doc.fatal:
        return LoadResult(None, tuple(diags), text, doc)
    if not isinstance(doc.data, dict):
        diags.append(Diagnostic(doc.span(()), "CC102", f"a rule set is a YAML mapping, not {_kind(doc.data)}"))
        return LoadResult(None, tuple(diags), text, doc)
    diags.extend(validate(doc))
    builder = _Builder(doc, diags)
    ruleset = builder.build()
    diags.sort(key=lambda d: (d.span.line, d.span.column, d.code))
    return LoadResult(ruleset, tuple(_dedupe(diags)), text, doc)


def _dedupe(diags):
    seen = set()
    for d in diags:
        key = (d.span.line, d.span.column, d.code, d.message)
        if key not in seen:
            seen.add(key)
            yield d


def _phrasings(says) -> tuple[str, ...]:
    """An action's ``says``: one string, or a list of its phrasings (what is not a string the schema reported)."""
    if isinstance(says, str):
        return (says,)
    return tuple(dict.fromkeys(t for t in _list(says) if isinstance(t, str)))


def _strings(values) -> list:
    return [x for x in values if isinstance(x, str)]


def _representation(value: dict) -> tuple[str, str] | None:
    """(model name, weights' SHA-256) of a ``matcher.representation`` the schema let through, else None."""
    if isinstance(value.get("name"), str) and isinstance(value.get("sha256"), str):
        return (value["name"], value["sha256"])
    return None


def _kind(value) -> str:
    return "an empty file" if value is None else f"a {type(value).__name__}"


def suggest(name: str, known) -> str:
    """'; did you mean X?' for the closest known name, or ''."""
    hint = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    return f"; did you mean {hint[0]!r}?" if hint else ""


class _Builder:
    """Turns validated plain data into the model, reporting what does not fit."""

    def __init__(self, doc: YamlDocument, diags: list[Diagnostic]):
        self.doc = doc
        self.diags = diags
        self.data = doc.data

    def error(self, span: Span, code: str, message: str) -> None:
        self.diags.append(Diagnostic(span, code, message))

    def build(self) -> RuleSet:
        actions = self.actions()
        self.roles = {a.id: a.role for a in actions}
        self.locations = tuple(x for x in _list(self.data.get("locations")) if isinstance(x, str))
        topics = self.topics()
        self.topic_ids = {t.id for t in topics}
        for action in actions:
            if action.location is not None:
                self.check_location(action.location, self.doc.span(("actions", action.id, "location")))
        rules = self.rules()
        matcher = self.data.get("matcher") if isinstance(self.data.get("matcher"), dict) else {}
        representation = matcher.get("representation") if isinstance(matcher.get("representation"), dict) else {}
        settings = MatcherSettings(
            threshold=_number(matcher.get("threshold"), MatcherSettings.threshold),
            keyword_weight=_number(matcher.get("keyword_weight"), MatcherSettings.keyword_weight),
            prune=_number(matcher.get("prune"), MatcherSettings.prune),
            word_threshold=_number(matcher.get("word_threshold"), MatcherSettings.word_threshold),
            word_typos=int(_number(matcher.get("word_typos"), MatcherSettings.word_typos)),
            topic_from_examples=matcher.get("topic_from_examples", True) is not False,
            topic_recall=matcher.get("topic_recall", True) is not False,
            representation=_representation(representation),
            embedding_share=_number(representation.get("share"), MatcherSettings.embedding_share),
            word_meaning=_number(representation.get("word_meaning"), MatcherSettings.word_meaning),
        )
        compiled = self.data.get("compiled")
        return RuleSet(
            name=str(self.data.get("name") or ""),
            description=self.data.get("description") if isinstance(self.data.get("description"), str) else None,
            actions=actions,
            topics=topics,
            rules=rules,
            plugins=self.plugins(),
            matcher=settings,
            locations=self.locations,
            compiled=tuple(compiled.items()) if isinstance(compiled, dict) else (),
            path=self.doc.path,
        )

    # -- actions and topics -------------------------------------------------

    def actions(self) -> tuple[Action, ...]:
        out = []
        for action_id, entry in _dict(self.data.get("actions")).items():
            if not isinstance(entry, dict):
                continue
            role = entry.get("role") if entry.get("role") in ROLES else None
            examples = _list(entry.get("examples"))
            # nearly always all strings, seen at C speed; else the schema reported the others, which are dropped
            examples = tuple(examples if all(map(isinstance, examples, repeat(str))) else _strings(examples))
            phrasings = _phrasings(entry.get("says"))
            out.append(
                Action(
                    id=action_id,
                    role=role,
                    says=phrasings[0] if phrasings else "",
                    also_says=phrasings[1:],
                    examples=examples,
                    size=entry.get("size") if isinstance(entry.get("size"), int) else None,
                    motion=entry.get("motion") if isinstance(entry.get("motion"), str) else None,
                    location=entry.get("location") if isinstance(entry.get("location"), str) else None,
                    span=self.doc.span(("actions", action_id), key=True),
                )
            )
        return tuple(out)

    def topics(self) -> tuple[Topic, ...]:
        out = []
        trigger_of: dict[str, str] = {}
        word_of: dict[str, tuple[str, str]] = {}  # stem -> (topic, the word as written)
        for topic_id, entry in _dict(self.data.get("topics")).items():
            entry = entry if isinstance(entry, dict) else {}
            if topic_id == "none":
                self.error(
                    self.doc.span(("topics", topic_id), key=True), "CC102", "'none' is reserved for 'no topic yet'"
                )
            members = self.id_list(("topics", topic_id, "actions"))
            triggers = self.id_list(("topics", topic_id, "triggers"))
            for i, action_id in enumerate(triggers):
                if action_id in trigger_of and trigger_of[action_id] != topic_id:
                    self.error(
                        self.doc.span(("topics", topic_id, "triggers", i)),
                        "CC105",
                        f"action {action_id!r} is already a trigger of topic {trigger_of[action_id]!r}; "
                        "an action can move the topic state to one topic only",
                    )
                trigger_of.setdefault(action_id, topic_id)
            words = []
            for i, word in enumerate(_list(entry.get("words"))):
                if not isinstance(word, str):
                    continue  # the schema reports it
                stem = stem_word(word)
                if stem in word_of and word_of[stem][0] != topic_id:
                    other, said = word_of[stem]
                    same = f"the same stem as {said!r}, " if said != word else ""
                    self.error(
                        self.doc.span(("topics", topic_id, "words", i)),
                        "CC105",
                        f"word {word!r} is {same}already a word of topic {other!r}; a word can move the topic "
                        "state to one topic only",
                    )
                word_of.setdefault(stem, (topic_id, word))
                words.append(word)
            out.append(
                Topic(
                    id=topic_id,
                    actions=members,
                    triggers=triggers,
                    words=tuple(words),
                    description=entry.get("description") if isinstance(entry.get("description"), str) else None,
                    span=self.doc.span(("topics", topic_id), key=True),
                )
            )
        return tuple(out)

    def id_list(self, path) -> tuple[str, ...]:
        out = []
        node = self.doc.data
        for key in path:
            node = node.get(key) if isinstance(node, dict) else None
        for i, action_id in enumerate(_list(node)):
            if not isinstance(action_id, str):
                continue
            if action_id not in self.roles:
                self.undefined("action", action_id, self.doc.span(path + (i,)), self.roles)
            out.append(action_id)
        return tuple(out)

    def undefined(self, kind: str, name: str, span: Span, known) -> None:
        self.error(span, "CC104", f"undefined {kind} {name!r}{suggest(name, known)}")

    def check_location(self, location: str, span: Span) -> None:
        if location not in self.locations:
            hint = suggest(location, self.locations) or (
                " (declare it under 'locations')" if not self.locations else ""
            )
            self.error(span, "CC104", f"undefined location {location!r}{hint}")

    # -- rules -----------------------------------------------------------------

    def rules(self) -> tuple[Rule, ...]:
        out = []
        for index, entry in enumerate(_list(self.data.get("rules"))):
            rule = self.rule(index, entry)
            if rule is not None:
                out.append(rule)
        return tuple(out)

    def rule(self, index: int, entry) -> Rule | None:
        path = ("rules", index)
        fields = entry if isinstance(entry, dict) else {}
        line = entry if isinstance(entry, str) else fields.get("rule")
        if not isinstance(line, str):
            return None
        line_path = path if isinstance(entry, str) else path + ("rule",)
        span = self.doc.span(path)
        locate = self.column_mapper(line_path, line, span if line_path == path else None)
        try:
            conditions, effects = parse_rule(line, locate)
        except RuleSyntaxError as exc:
            self.error(locate(exc.error.column), "CC103", f"rule syntax: {exc.error.message}")
            return None
        self.check_rule(conditions, effects, span)
        alternatives = tuple(
            (k, float(v))
            for k, v in _dict(fields.get("alternatives")).items()
            if isinstance(v, (int, float)) and not isinstance(v, bool)
        )
        for name, _ in alternatives:
            self.check_action(name, "agent", self.doc.span(path + ("alternatives", name), key=True), "an alternative")
        return Rule(
            conditions=conditions,
            effects=effects,
            support=fields.get("support") if isinstance(fields.get("support"), int) else None,
            probability=_number(fields.get("probability"), None),
            alternatives=alternatives,
            source=fields.get("source") if fields.get("source") in SOURCES else "hand",
            locked=fields.get("locked") is True,
            evidence=tuple(str(x) for x in _list(fields.get("evidence"))),
            span=span,
        )

    def check_rule(self, conditions, effects, span: Span) -> None:
        seen: dict[str, Condition] = {}
        customer_kinds = ("customer", "silence", "unknown")
        for cond in conditions:
            family = "customer" if cond.kind in customer_kinds else cond.kind
            if family in seen:
                self.error(
                    cond.span or span, "CC103", f"rule has two {family} conditions; a rule names each at most once"
                )
            seen[family] = cond
            if cond.kind == "otherwise" and len(conditions) > 1:
                self.error(cond.span or span, "CC103", "'otherwise' is the only condition of a default rule")
            if cond.kind == "customer":
                self.check_action(cond.value, "customer", cond.span, "'customer'")
            elif cond.kind == "after":
                self.check_action(cond.value, "agent", cond.span, "'after'")
            elif cond.kind == "topic" and cond.value is not None and cond.value not in self.topic_ids:
                self.undefined("topic", cond.value, cond.span, self.topic_ids)
            elif cond.kind == "at":
                self.check_location(cond.value, cond.span)
        kinds = [e.kind for e in effects]
        for kind in ("say", "topic"):
            if kinds.count(kind) > 1:
                self.error(span, "CC103", f"rule has {kinds.count(kind)} '{kind}' effects; at most one is allowed")
        for eff in effects:
            if eff.kind == "say":
                self.check_action(eff.value, "agent", eff.span, "'say'")
            elif eff.value is not None and eff.value not in self.topic_ids:
                self.undefined("topic", eff.value, eff.span, self.topic_ids)

    def check_action(self, name: str, role: str, span: Span, what: str) -> None:
        if name not in self.roles:
            known = [a for a, r in self.roles.items() if r == role]
            self.undefined(f"{role} action", name, span, known)
        elif self.roles[name] is not None and self.roles[name] != role:
            self.error(span, "CC104", f"{what} needs {_a(role)} action, but {name!r} is {_a(self.roles[name])} action")

    def column_mapper(self, path, line: str, start: Span | None = None):
        """Map a 1-based column in the rule text to a span in the file (``start``: the span at ``path``, if known)."""
        start = start or self.doc.span(path)
        style, begin, end = self.doc.scalar(path)
        raw = self.doc.text[begin:end]
        quote = 1 if style in ("'", '"') else 0
        if "\n" not in raw and raw[quote : quote + len(line)] == line:
            return lambda column: Span(start.path, start.line, start.column + quote + column - 1)
        offset = raw.find(line) if line else -1
        if offset < 0:
            return lambda column: start  # folded over lines or escaped: point at the scalar
        # a block scalar (`>-`) holding the line verbatim: find where that line starts
        text = self.doc.text
        at = begin + offset
        line_no = text.count("\n", 0, at) + 1
        col0 = at - (text.rfind("\n", 0, at) + 1)
        return lambda column: Span(start.path, line_no, col0 + column)

    # -- plugins ---------------------------------------------------------------

    def plugins(self) -> tuple[Plugin, ...]:
        out = []
        for index, entry in enumerate(_list(self.data.get("plugins"))):
            if (
                not isinstance(entry, dict)
                or not isinstance(entry.get("kind"), str)
                or not isinstance(entry.get("path"), str)
            ):
                continue
            out.append(
                Plugin(
                    kind=entry["kind"],
                    path=entry["path"],
                    sha256=entry.get("sha256") if isinstance(entry.get("sha256"), str) else None,
                    weight=_number(entry.get("weight"), 1.0),
                    options=tuple(_dict(entry.get("options")).items()),
                    span=self.doc.span(("plugins", index)),
                )
            )
        return tuple(out)


def _a(word: str) -> str:
    return f"an {word}" if word[:1] in "aeiou" else f"a {word}"


def _dict(value) -> dict:
    return value if isinstance(value, dict) else {}


def _list(value) -> list:
    return value if isinstance(value, list) else []


def _number(value, default):
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    return default
