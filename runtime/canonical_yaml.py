"""A reader for the block layout cuecard's writer emits, without libyaml's events; anything else is declined.

Reading a 10,000-rule set through libyaml made 370,000 events and twice as
many marks, most of them for example utterances written one per line
(``      - how much is it``), a large part of an uncached load.  The
writer's layout is a small part of YAML: block mappings and sequences
indented by two, one scalar per line, plain or quoted on that line, ``[]``
and ``{}``.  This reader takes exactly that part, line by line (a run of
plain sequence items with one regular expression), and gives the same data
and the same positions as reading the parser's events
(:mod:`.yamlsource`); a test compares the two on every committed file, on
written rule sets holding every kind of scalar, and on damaged copies.

It declines -- :func:`read_canonical` returns None and the caller reads the
events -- at the first thing outside that part: flow collections, block or
multi-line scalars, escapes, tabs, anchors, tags, directives, a key written
twice, an empty value, a dedent to no open level.  Whatever it declines,
including every error, is read and reported as before, so a hand-edited file
is never read differently, only sometimes more slowly.
"""

from __future__ import annotations

import re
from itertools import accumulate

import yaml

from .yaml_document import MAX_DEPTH, YamlDocument, spaceless_firsts

# what a plain scalar may not begin with ('-', '?' and ':' only where a space follows them)
_INDICATORS = frozenset("-?:,[]{}#&*!|>'\"%@`")
# characters that end or break a line, or that libyaml refuses, anywhere in the text: such a file takes the long way
_UNSAFE_TEXT = re.compile("[\t\r\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u2028\u2029\ufeff\ufffe\uffff\ud800-\udfff]")
_ASCII_ALLOWED = bytes([10, *range(32, 127)])
_KEY = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-/]*\Z")
_SINGLE_QUOTED = re.compile(r"'((?:[^']|'')*)'\Z")
_DOUBLE_QUOTED = re.compile(r'"([^"\\]*)"\Z')
# a plain scalar on one line: no ': ' (a key), no ' #' (a comment), not ending in ':' or a space
_PLAIN_REST = r"(?:[^\n:#]|:(?=[^ \n])|(?<=[^ ])#)*(?<![ :])"
# its first character: no indicator, but '-', '?' or ':' before a character that is not a space
_PLAIN_FIRST = r"(?:[^-?:,\[\]{}#&*!|>'\"%@` \n]|[-?:](?=[^ \n]))"
_PLAIN = re.compile(_PLAIN_FIRST + _PLAIN_REST + r"\Z")
# an item of a one-line flow collection the writer emits: a word of id characters, '#' and '.', or a number
_FLOW_WORD = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.#\-]*\Z")

_IMPLICIT = dict(yaml.SafeLoader.yaml_implicit_resolvers)
_RESOLVABLE = frozenset(_IMPLICIT)
_SPACELESS_FIRST = spaceless_firsts(_IMPLICIT)
_CONSTRUCT = {
    "tag:yaml.org,2002:null": yaml.constructor.SafeConstructor.construct_yaml_null,
    "tag:yaml.org,2002:bool": yaml.constructor.SafeConstructor.construct_yaml_bool,
    "tag:yaml.org,2002:int": yaml.constructor.SafeConstructor.construct_yaml_int,
    "tag:yaml.org,2002:float": yaml.constructor.SafeConstructor.construct_yaml_float,
}
_CONSTRUCTOR = yaml.constructor.SafeConstructor()


class Declined(Exception):
    """The text leaves the writer's layout here; read it through the parser's events instead."""


class Node:
    """Where a value or key was written, with the attributes of the parser's event :mod:`.yamlsource` reads."""

    __slots__ = ("line", "column", "index", "end", "style")

    def __init__(self, line: int, column: int, index: int, end: int, style: str | None):
        self.line, self.column, self.index, self.end, self.style = line, column, index, end, style

    @property
    def start_mark(self) -> Node:
        return self  # it has the mark's line, column and index

    @property
    def end_mark(self) -> _End:
        return _End(self.end)


class _End:
    __slots__ = ("index",)

    def __init__(self, index: int):
        self.index = index


def read_canonical(path: str, text: str) -> YamlDocument | None:
    """``text`` read as :func:`.yamlsource.read_yaml` reads it, or None where it leaves the writer's layout."""
    if text.isascii():  # the common case, checked at memory speed
        if text.encode("ascii").translate(None, _ASCII_ALLOWED):
            return None
    elif _UNSAFE_TEXT.search(text):
        return None
    doc = YamlDocument(path=path, text=text)
    try:
        doc.data = _Reader(doc).document()
    except Declined:
        return None
    return doc


def one_line_word(text: str) -> bool:
    """Can ``text`` stand in a one-line flow collection this reader takes: one word of id characters, '#' and '.',
    that reads back as the same string?  (The writer keeps the others in block style.)"""
    if _FLOW_WORD.match(text) is None:
        return False
    try:
        return _plain_value(text) == text
    except Declined:
        return False


def _plain_value(value: str):
    """A plain scalar's data, resolved as PyYAML's resolver does (a date stays the text written)."""
    first = value[:1]
    if first not in _RESOLVABLE or (first in _SPACELESS_FIRST and " " in value):
        return value
    for tag, pattern in _IMPLICIT.get(first, ()):
        if pattern.match(value):
            build = _CONSTRUCT.get(tag)
            if build is not None:
                try:
                    return build(_CONSTRUCTOR, yaml.ScalarNode(tag, value))
                except (ValueError, yaml.YAMLError):
                    raise Declined(f"an unreadable {tag}") from None  # the event reader reports it
            if tag == "tag:yaml.org,2002:timestamp":
                return value
            raise Declined(f"a plain scalar resolved to {tag}")  # '<<', '=': the event reader reports them
    return value


def _run_patterns(indent: int) -> tuple[re.Pattern, re.Pattern, re.Pattern, str]:
    """(the lines of a run of items, an item beginning with what no plain scalar may, an item that may resolve,
    the text before each item)."""
    prefix = "\n" + " " * indent + "- "
    item = re.escape(prefix[1:])
    at_line = re.escape(prefix)
    bad_first = re.escape("".join(sorted(_INDICATORS - set("-?:"))))
    spaceless = re.escape("".join(sorted(_SPACELESS_FIRST - {""})))
    others = re.escape("".join(sorted(_RESOLVABLE - _SPACELESS_FIRST - {""})))
    return (
        re.compile(f"(?:{item}[^\n]*\n)+"),
        re.compile(f"{at_line}(?:[{bad_first} \n]|[-?:][ \n])"),
        re.compile(f"{at_line}(?:[{others}]|[{spaceless}][^ \n]*\n)"),
        prefix,
    )


_RUN_PATTERNS: dict[int, tuple] = {}


class ItemNodes:
    """The nodes of a sequence's scalar items (None for a collection item), each made when it is asked for.

    Most items are example utterances whose node nobody asks for; an item read in a run is kept as its line's
    number until then.
    """

    __slots__ = ("_entries", "_lines", "_lengths", "_column")

    def __init__(self, lines: list, lengths: list, column: int):
        self._entries: list = []
        self._lines, self._lengths, self._column = lines, lengths, column

    def __len__(self) -> int:
        return len(self._entries)

    def __getitem__(self, k: int):
        entry = self._entries[k]
        if type(entry) is not int:
            return entry
        column = self._column
        index = self._lengths[entry] + entry + column
        return Node(entry, column, index, index + len(self._lines[entry]) - column, None)

    def __iter__(self):
        return (self[k] for k in range(len(self._entries)))


class _Frame:
    __slots__ = ("indent", "container", "path", "items")

    def __init__(self, indent: int, container, path: tuple, items: ItemNodes | None):
        self.indent, self.container, self.path, self.items = indent, container, path, items


class _Reader:
    def __init__(self, doc: YamlDocument):
        self.doc, self.text = doc, doc.text
        self.keys: set = set()  # keys already found well formed ('role', 'says', ...)
        self.lines = doc.text.split("\n")
        # a line's first character is at lengths[i] + i (the lines before it and their line breaks)
        self.lengths = list(accumulate(map(len, self.lines), initial=0))

    def scalar(self, raw: str, line: int, column: int):
        """(data, node) of a scalar written as ``raw`` at (line, column)."""
        first = raw[:1]
        index = (self.lengths[line] + line) + column
        end = index + len(raw)
        if first == "'":
            match = _SINGLE_QUOTED.match(raw)
            if match is None:
                raise Declined("a single-quoted scalar not closed on its line")
            return match.group(1).replace("''", "'"), Node(line, column, index, end, "'")
        if first == '"':
            match = _DOUBLE_QUOTED.match(raw)
            if match is None:
                raise Declined("a double-quoted scalar with an escape, or not closed on its line")
            return match.group(1), Node(line, column, index, end, '"')
        if _PLAIN.match(raw) is None:
            raise Declined("not a one-line plain scalar")
        return _plain_value(raw), Node(line, column, index, end, None)

    def key(self, raw: str, line: int, column: int) -> tuple[str, Node]:
        index = (self.lengths[line] + line) + column
        if len(raw) > 1000:
            raise Declined("a long key")
        if raw[:1] == "'":
            match = _SINGLE_QUOTED.match(raw)
            if match is None:
                raise Declined("a quoted key")
            return match.group(1).replace("''", "'"), Node(line, column, index, index + len(raw), "'")
        if raw not in self.keys:
            if _KEY.match(raw) is None:
                raise Declined("a key outside [A-Za-z0-9_.-/]")
            self.keys.add(raw)
        return raw, Node(line, column, index, index + len(raw), None)

    def value(self, raw: str, path: tuple, line: int, column: int):
        """The data of an inline value, recording its node under ``path``."""
        if raw == "[]" or raw == "{}":
            index = (self.lengths[line] + line) + column
            self.doc.nodes[path] = Node(line, column, index, index + 1, None)
            if raw == "{}":
                return {}
            self.doc.items[path] = ItemNodes(self.lines, self.lengths, column)
            return []
        if raw[0] == "[" or raw[0] == "{":
            return self.flow(raw, path, line, column)
        data, node = self.scalar(raw, line, column)
        self.doc.nodes[path] = node
        return data

    def flow(self, raw: str, path: tuple, line: int, column: int):
        """A one-line flow sequence of plain words (``[a, b#2]``) or mapping of them (``{a: 0.5, b: 0.25}``): the
        writer's rule evidence and alternatives.  Anything else in brackets is declined."""
        closing = "]" if raw[0] == "[" else "}"
        if raw[-1] != closing or "  " in raw:
            raise Declined("a flow collection over more than one line, or spaced unusually")
        start = (self.lengths[line] + line) + column
        self.doc.nodes[path] = Node(line, column, start, start + 1, None)  # as the parser's start event: '[' alone
        out: list | dict = [] if closing == "]" else {}
        items = ItemNodes(self.lines, self.lengths, column) if closing == "]" else None
        offset = 1
        for part in raw[1:-1].split(", "):
            if closing == "]":
                if _FLOW_WORD.match(part) is None:
                    raise Declined("a flow item that is not one plain word")
                index = start + offset
                items._entries.append(Node(line, column + offset, index, index + len(part), None))
                out.append(_plain_value(part))
            else:
                key, sep, value = part.partition(": ")
                if not sep or _FLOW_WORD.match(key) is None or _FLOW_WORD.match(value) is None or key in out:
                    raise Declined("a flow pair that is not two plain words")
                key_data, key_node = self.key(key, line, column + offset)
                child = path + (key_data,)
                self.doc.key_nodes[child] = key_node
                at = column + offset + len(key) + 2
                index = (self.lengths[line] + line) + at
                self.doc.nodes[child] = Node(line, at, index, index + len(value), None)
                out[key_data] = _plain_value(value)
            offset += len(part) + 2
        if items is not None:
            self.doc.items[path] = items
        return out

    def plain_run(self, frame: _Frame, i: int) -> int:
        """Read the items that are plain strings, from line ``i`` on, at once; the line after them (``i``: none)."""
        patterns = _RUN_PATTERNS.get(frame.indent)
        if patterns is None:
            patterns = _RUN_PATTERNS[frame.indent] = _run_patterns(frame.indent)
        lines_of, not_first, resolvable, at_line = patterns
        block = lines_of.match(self.text, self.lengths[i] + i)
        if block is None:
            return i
        block = "\n" + block.group()  # every item's line begins with "\n" + its prefix
        if ": " in block or " #" in block or " \n" in block or ":\n" in block or not_first.search(block):
            return i  # not all plain scalars on one line: item by item
        values = block[:-1].split(at_line)
        del values[0]
        if ("#" in block or ":" in block) and any(
            _PLAIN.match(value) is None for value in values if "#" in value or ":" in value
        ):
            return i
        if resolvable.search(block):  # some item may be something else than a string
            values = [
                v if (f := v[0]) not in _RESOLVABLE or (f in _SPACELESS_FIRST and " " in v) else _plain_value(v)
                for v in values
            ]
        frame.items._entries.extend(range(i, i + len(values)))
        frame.container.extend(values)
        return i + len(values)

    def document(self):
        doc, lines = self.doc, self.lines
        stack: list[_Frame] = []
        pending = None  # (path, indent, parent container, key) of a key whose value is the block below it
        root = None
        i, n = 0, len(lines)
        while i < n:
            text = lines[i]
            content = text.lstrip(" ")
            if not content or content[0] == "#":  # blank or a comment line
                i += 1
                continue
            indent = len(text) - len(content)
            dash = content[:2] == "- "
            if content[0] == "-" and not dash:
                raise Declined("'-' not followed by a space")
            if pending is not None:
                path, parent_indent, parent, key = pending
                pending = None
                if indent <= parent_indent:
                    raise Declined("an empty value, or a sequence not indented under its key")
                items = ItemNodes(lines, self.lengths, indent + 2) if dash else None
                frame = _Frame(indent, [] if dash else {}, path, items)
                here = (self.lengths[i] + i) + indent
                doc.nodes[path] = Node(i, indent, here, here, None)
                if dash:
                    doc.items[path] = items
                parent[key] = frame.container
                stack.append(frame)
            elif root is None:
                if dash:
                    raise Declined("the top level is not a mapping")
                root = {}
                here = (self.lengths[i] + i) + indent
                doc.nodes[()] = Node(i, indent, here, here, None)
                stack.append(_Frame(indent, root, (), None))
            else:
                while stack and stack[-1].indent > indent:
                    stack.pop()
                if not stack or stack[-1].indent != indent:
                    raise Declined("a dedent to no open level")
            if len(stack) > MAX_DEPTH:
                raise Declined("deep nesting")
            frame = stack[-1]
            if not dash:
                if frame.items is not None:
                    raise Declined("a key in a sequence")
                pending = self.entry(frame, content, i, indent)
                i += 1
                continue
            if frame.items is None:
                raise Declined("a sequence item in a mapping")
            after = self.plain_run(frame, i)
            if after != i:
                i = after
                continue
            body = content[2:]
            column = indent + 2
            if not body or body[0] == " " or body[0] == "-" and body[1:2] in ("", " "):
                raise Declined("a nested sequence, or an empty item")
            quoted = body[0] in "'\"" and (_SINGLE_QUOTED.match(body) or _DOUBLE_QUOTED.match(body))
            if not quoted and (": " in body or body[-1] == ":"):
                # an item that is a mapping: its keys stand two to the right of the dash
                item_path = frame.path + (len(frame.container),)
                mapping: dict = {}
                here = (self.lengths[i] + i) + column
                doc.nodes[item_path] = Node(i, column, here, here, None)
                frame.items._entries.append(None)
                frame.container.append(mapping)
                frame = _Frame(column, mapping, item_path, None)
                stack.append(frame)
                pending = self.entry(frame, body, i, column)
            else:
                data, node = self.scalar(body, i, column)
                frame.items._entries.append(node)
                frame.container.append(data)
            i += 1
        if pending is not None or root is None:
            raise Declined("an empty value at the end, or no content")
        return root

    def entry(self, frame: _Frame, content: str, line: int, column: int):
        """Read ``key: value`` (or ``key:``) into the mapping of ``frame``; the pending key when the value is below."""
        key_raw, sep, raw = content.partition(": ")
        if not sep:
            if content[-1] != ":":
                raise Declined("a line that is neither a key nor an item")
            key_raw = content[:-1]
        key, key_node = self.key(key_raw, line, column)
        mapping = frame.container
        if key in mapping:
            raise Declined("a duplicate key")  # the event reader reports it
        child = frame.path + (key,)
        self.doc.key_nodes[child] = key_node
        if not sep:
            mapping[key] = None  # keeps the keys' order; the block below replaces it
            return (child, frame.indent, mapping, key)
        if not raw or raw[0] == " ":
            raise Declined("a value after more than one space")
        mapping[key] = self.value(raw, child, line, column + len(key_raw) + 2)
        return None
