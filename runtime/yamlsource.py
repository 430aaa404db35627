"""Read an untrusted YAML file into plain data, remembering where every node is.

The data is built straight from the parser's events, never through PyYAML's
constructor, so nothing in the file can run code: only the standard scalar
tags are accepted, anchors and aliases are refused where they are written (the
'billion laughs' expansion needs them, and rule sets have no use for them),
nesting depth and file size are bounded, and duplicate mapping keys -- which
PyYAML silently resolves to the last one -- are reported.  A file in the
writer's own layout is read by :mod:`.canonical_yaml` first, which gives the
same document faster or declines, and only what it declines is read here.
"""

from __future__ import annotations

import yaml

from .canonical_yaml import read_canonical
from .errors import Diagnostic, Span
from .yaml_document import MAX_BYTES, MAX_DEPTH, Path, YamlDocument, mark_span, spaceless_firsts

__all__ = ["MAX_BYTES", "MAX_DEPTH", "Path", "YamlDocument", "decode", "read_yaml"]


class AliasError(yaml.MarkedYAMLError):
    """Anchors and aliases are refused where they are written."""


# libyaml's parser (C, ten times faster) where PyYAML was built with it; both give the same events and marks
PARSER = yaml.CSafeLoader if getattr(yaml, "__with_libyaml__", False) else yaml.SafeLoader


def decode(path: str, raw: bytes, max_bytes: int = MAX_BYTES) -> tuple[str | None, list[Diagnostic]]:
    """Bytes to text, or the reason they are not a readable YAML file."""
    if len(raw) > max_bytes:
        return None, [Diagnostic(Span(path, 1, 1), "CC101", f"file is {len(raw)} bytes, over the limit of {max_bytes}")]
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        col = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
        return None, [Diagnostic(Span(path, line, col), "CC101", f"file is not UTF-8: {exc.reason}")]
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n") + 1
        return None, [Diagnostic(Span(path, line, 1), "CC101", "file contains a NUL byte; is it a binary file?")]
    return text, []


def read_yaml(path: str, text: str, parser=PARSER, *, layout: bool = True) -> YamlDocument:
    """Parse ``text`` (the contents of ``path``) into a :class:`YamlDocument`; ``parser``: a PyYAML safe loader.

    ``layout``: first try the reader of the writer's own layout (:mod:`.canonical_yaml`), which gives the same
    document, faster, or declines; the parser's events are read where it declines (only with the default parser).
    """
    if layout and parser is PARSER:
        doc = read_canonical(path, text)
        if doc is not None:
            return doc
    doc = YamlDocument(path=path, text=text)
    loader = parser(text)
    try:
        doc.data = _Converter(doc, loader).document()
    except AliasError as exc:
        doc.diagnostics.append(Diagnostic(mark_span(path, exc.problem_mark), "CC101", exc.problem))
        doc.fatal = True
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = mark_span(path, mark) if mark else Span(path, 1, 1)
        message = " ".join(p for p in (exc.context, exc.problem) if p)
        doc.diagnostics.append(Diagnostic(where, "CC101", f"YAML syntax error: {message}"))
        doc.fatal = True
    except yaml.YAMLError as exc:  # e.g. a reader error on a control character
        mark = getattr(exc, "mark", None) or getattr(exc, "problem_mark", None)
        where = Span(path, 1, 1)
        if mark is not None and hasattr(mark, "line"):
            where = mark_span(path, mark)
        doc.diagnostics.append(Diagnostic(where, "CC101", f"YAML error: {exc}".splitlines()[0]))
        doc.fatal = True
    finally:
        loader.dispose()
    if doc.fatal:  # what was read before the fatal error is dropped, and what it said: the error is the news
        doc.data, doc.nodes, doc.key_nodes, doc.items = None, {}, {}, {}
        doc.diagnostics = doc.diagnostics[-1:]
    return doc


_STR = "tag:yaml.org,2002:str"
_SEQ = "tag:yaml.org,2002:seq"
_MAP = "tag:yaml.org,2002:map"
_MERGE = "tag:yaml.org,2002:merge"


class _AnyCharacter(frozenset):
    def __contains__(self, item) -> bool:
        return True


_ANY_CHARACTER = _AnyCharacter()


class _Converter:
    """Plain data straight from the parser's events, as PyYAML's composer and our checks would give it.

    No node tree is built: each event is converted as it comes and kept (it has the node's marks and style)
    for :meth:`YamlDocument.span`.  A rule set of 10,000 rules is 350,000 nodes, and composing them into
    objects only to walk them once cost a third of the time of reading one.  Tags are resolved as PyYAML's
    resolver does; its regular expressions run only on plain scalars whose first character one of them can
    match.
    """

    def __init__(self, doc: YamlDocument, loader):
        self.doc = doc
        self.loader = loader
        c = yaml.constructor.SafeConstructor()
        self.scalars = {
            "tag:yaml.org,2002:null": c.construct_yaml_null,
            "tag:yaml.org,2002:bool": c.construct_yaml_bool,
            "tag:yaml.org,2002:int": c.construct_yaml_int,
            "tag:yaml.org,2002:float": c.construct_yaml_float,
            "tag:yaml.org,2002:timestamp": lambda node: node.value,  # a date-looking string stays a string
        }
        # PyYAML's resolver, inlined: it looks up the patterns by the value's first character
        self.implicit = (
            None
            if None in loader.yaml_implicit_resolvers or loader.yaml_path_resolvers
            else dict(loader.yaml_implicit_resolvers)
        )
        # First characters a resolver pattern may match, and of those the ones whose patterns all refuse a space:
        # most scalars (utterances, rule lines) are plain strings known to be strings from these two checks alone.
        if self.implicit is None:
            self.resolvable, self.spaceless = _ANY_CHARACTER, frozenset()
        else:
            self.resolvable = frozenset(self.implicit)
            self.spaceless = spaceless_firsts(self.implicit)
        # without a '&' or a '*' in the text there is no anchor nor alias to refuse: read the events as they come
        if "&" not in doc.text and "*" not in doc.text:
            self.next_event = loader.get_event

    def error(self, event, message: str, code: str = "CC101") -> None:
        self.doc.diagnostics.append(Diagnostic(mark_span(self.doc.path, event.start_mark), code, message))

    def next_event(self):
        event = self.loader.get_event()
        if type(event) is yaml.AliasEvent or getattr(event, "anchor", None):
            raise AliasError(None, None, "anchors and aliases are not supported in cuecard files", event.start_mark)
        return event

    def document(self):
        """The one document's data (None if the stream is empty)."""
        self.next_event()  # stream start
        if type(self.next_event()) is yaml.StreamEndEvent:
            return None
        data = self.value(self.next_event(), (), 0)
        self.next_event()  # document end
        event = self.next_event()
        if type(event) is not yaml.StreamEndEvent:
            root = self.doc.nodes[()]
            raise yaml.composer.ComposerError(
                "expected a single document in the stream",
                root.start_mark,
                "but found another document",
                event.start_mark,
            )
        return data

    def tag(self, event) -> str:
        tag = event.tag
        if tag is not None and tag != "!":
            return tag
        if type(event) is yaml.ScalarEvent:
            if not event.implicit[0]:
                return _STR
            value = event.value
            if self.implicit is None:
                return self.loader.resolve(yaml.ScalarNode, value, event.implicit)
            for tag, pattern in self.implicit.get(value[0] if value else "", ()):
                if pattern.match(value):
                    return tag
            return _STR
        return _SEQ if type(event) is yaml.SequenceStartEvent else _MAP

    def value(self, event, path: Path, depth: int):
        self.doc.nodes[path] = event
        if depth > MAX_DEPTH:
            self.error(event, f"YAML nesting is too deep (limit {MAX_DEPTH})")
            self.skip(event)
            return None
        kind = type(event)
        if kind is yaml.ScalarEvent:
            return self.scalar(event)
        tag = self.tag(event)
        if kind is yaml.SequenceStartEvent:
            if tag != _SEQ:
                self.error(event, f"unsupported YAML tag {tag!r}")
            out, i = [], 0
            items = self.doc.items[path] = []
            get, tag_of = self.next_event, self.tag
            resolvable, spaceless = self.resolvable, self.spaceless
            shallow = depth < MAX_DEPTH
            while (kind := type(item := get())) is not yaml.SequenceEndEvent:
                if kind is yaml.ScalarEvent and shallow:  # most items are strings: no call for them
                    items.append(item)
                    value = item.value
                    if item.tag is None and (
                        not item.implicit[0]
                        or (first := value[:1]) not in resolvable
                        or (first in spaceless and " " in value)
                    ):
                        out.append(value)
                    else:
                        tag = tag_of(item)
                        out.append(value if tag == _STR else self.scalar(item, tag))
                else:
                    items.append(None)
                    out.append(self.value(item, path + (i,), depth + 1))
                i += 1
            return out
        if tag != _MAP:
            self.error(event, f"unsupported YAML tag {tag!r}")
        return self.mapping(path, depth)

    def scalar(self, event, tag: str | None = None):
        tag = tag or self.tag(event)
        if tag == _STR:
            return event.value
        build = self.scalars.get(tag)
        if build is None:
            self.error(event, f"unsupported YAML tag {tag!r}")
            return None
        node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style)
        try:
            return build(node)
        except (ValueError, yaml.YAMLError):
            self.error(event, f"unreadable {tag.rsplit(':', 1)[-1]} value {event.value!r}")
            return None

    def mapping(self, path: Path, depth: int):
        out: dict = {}
        doc = self.doc
        resolvable, spaceless = self.resolvable, self.spaceless
        while type(key_event := self.next_event()) is not yaml.MappingEndEvent:
            if type(key_event) is not yaml.ScalarEvent or (
                (key_event.tag is not None or key_event.value[:1] in resolvable) and self.tag(key_event) == _MERGE
            ):
                self.error(key_event, "mapping keys must be plain strings")
                self.skip(key_event)
                self.skip(self.next_event())
                continue
            key = key_event.value  # 'no', 'yes', 3008: ids stay the text that was written
            child = path + (key,)
            if key in out:
                first = doc.key_nodes[child].start_mark.line + 1
                self.error(key_event, f"duplicate key {key!r} (first defined at line {first})", code="CC105")
                self.skip(self.next_event())
                continue
            doc.key_nodes[child] = key_event
            event = self.next_event()
            if type(event) is yaml.ScalarEvent and depth < MAX_DEPTH:
                doc.nodes[child] = event
                value = event.value
                if event.tag is None and (
                    not event.implicit[0]
                    or (first := value[:1]) not in resolvable
                    or (first in spaceless and " " in value)
                ):
                    out[key] = value
                else:
                    tag = self.tag(event)
                    out[key] = value if tag == _STR else self.scalar(event, tag)
            else:
                out[key] = self.value(event, child, depth + 1)
        return out

    def skip(self, event) -> None:
        """Read past the rest of the node ``event`` starts (its anchors and aliases refused all the same)."""
        open_collections = int(type(event) in (yaml.SequenceStartEvent, yaml.MappingStartEvent))
        while open_collections:
            kind = type(self.next_event())
            if kind in (yaml.SequenceStartEvent, yaml.MappingStartEvent):
                open_collections += 1
            elif kind in (yaml.SequenceEndEvent, yaml.MappingEndEvent):
                open_collections -= 1
