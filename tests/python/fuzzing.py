"""Seeded mutations of objsearch's input files, for tests/python/test_fuzz.py.

Every mutator takes a random.Random and the original file's bytes and
returns (bytes, what): the mutated file and a short description of what was
done (for the failure message, with the seed). Nothing here knows the
formats' rules: the mutations are what a hostile but fair user would try
(byte flips, truncation, keys deleted or doubled, types swapped, numbers out
of range, deep nesting, invalid UTF-8, unknown fields, ids swapped, empty
arrays).
"""
from __future__ import annotations

import json
import random
import re
import xml.etree.ElementTree as ET
from typing import Any, List, Tuple

# ---- byte level (any format) ------------------------------------------------

INVALID_UTF8 = [b"\xff", b"\xfe\xff", b"\xc3", b"\xc0\xaf", b"\xed\xa0\x80", b"\xf8\x88\x80\x80\x80", b"\x80abc"]


def flip_bytes(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    b = bytearray(data)
    n = rng.choice([1, 1, 2, 8])
    for _ in range(n):
        i = rng.randrange(len(b))
        b[i] ^= 1 << rng.randrange(8)
    return bytes(b), f"{n} bit flips"


def truncate(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    n = rng.choice([0, 1, rng.randrange(len(data)), len(data) - 1])
    return data[:n], f"truncated to {n} bytes"


def insert_invalid_utf8(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    i = rng.randrange(len(data) + 1)
    junk = rng.choice(INVALID_UTF8)
    return data[:i] + junk + data[i:], f"{junk!r} at byte {i}"


def delete_span(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    i = rng.randrange(len(data))
    n = rng.randint(1, 40)
    return data[:i] + data[i + n:], f"deleted {n} bytes at {i}"


def duplicate_span(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    i = rng.randrange(len(data))
    n = rng.randint(1, 80)
    return data[:i + n] + data[i:i + n] + data[i + n:], f"doubled {n} bytes at {i}"


BYTE_MUTATIONS = [flip_bytes, truncate, insert_invalid_utf8, delete_span, duplicate_span]


def mutate_bytes(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    return rng.choice(BYTE_MUTATIONS)(rng, data)


# ---- values a field may be swapped for ----------------------------------------

class Raw:
    """JSON text written as is (what json.dumps cannot write: 1e400, NaN,
    invalid UTF-8, 100,000 levels of nesting)."""

    def __init__(self, text: bytes):
        self.text = text


def deep(rng: random.Random) -> Raw:
    n = rng.choice([20, 257, 3000, 100_000])
    if rng.random() < 0.5:
        return Raw(b"[" * n + b"]" * n)
    return Raw(b'{"a":' * n + b"1" + b"}" * n)


def odd_number(rng: random.Random) -> Any:
    return rng.choice([0, -1, -0.0, 1e-320, 0.1, 1e15, 1e308, -1e308, 2 ** 63, 2 ** 64 + 1, -(2 ** 63) - 1,
                       Raw(b"1e400"), Raw(b"-1e400"), Raw(b"1" * 400), Raw(b"NaN"), Raw(b"Infinity"), Raw(b"-Infinity"),
                       Raw(b"1e-400"), Raw(b"0x10"), Raw(b"01")])


def odd_string(rng: random.Random) -> Any:
    return rng.choice(["", " ", "x" * 10_000, "a\u0000b", "a\nb", "\u00e9\u4e2d\U0001f600", "..", "/", "%s%n",
                       Raw(b'"\xff\xfe"'), Raw(b'"abc\xc3"'), Raw(b'"\xed\xa0\x80"'), Raw(b'"\\ud800"')])


def swapped_type(rng: random.Random, value: Any) -> Any:
    """A value of another type (number <-> string <-> list <-> null ...)."""
    choices: List[Any] = [None, True, [], {}, [value], {"value": value}, odd_number(rng), odd_string(rng)]
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        choices += [str(value), [value, value]]
    elif isinstance(value, str):
        choices += [1, 0.5, -3]
    return rng.choice(choices)


# ---- JSON structure -------------------------------------------------------------

def _paths(node: Any, path: Tuple = ()) -> List[Tuple]:
    """Every path into a parsed JSON document (the root is ())."""
    out = [path]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, path + (i,))
    return out


def _get(doc: Any, path: Tuple) -> Any:
    for k in path:
        doc = doc[k]
    return doc


class Dup(dict):
    """A JSON object written with one key twice (the second value wins or is an error)."""

    def __init__(self, items: dict, key: str, second: Any):
        super().__init__(items)
        self.key, self.second = key, second


def dump(node: Any) -> bytes:
    if isinstance(node, Raw):
        return node.text
    if isinstance(node, dict):
        parts = [json.dumps(k).encode() + b":" + dump(v) for k, v in node.items()]
        if isinstance(node, Dup):
            parts.append(json.dumps(node.key).encode() + b":" + dump(node.second))
        return b"{" + b",".join(parts) + b"}"
    if isinstance(node, list):
        return b"[" + b",".join(dump(v) for v in node) + b"]"
    return json.dumps(node).encode()


def _set(doc: Any, path: Tuple, value: Any) -> Any:
    if not path:
        return value
    _get(doc, path[:-1])[path[-1]] = value
    return doc


def mutate_json_tree(rng: random.Random, doc: Any) -> Tuple[Any, str]:
    """One structural mutation of a parsed document (changed in place when it can be)."""
    paths = _paths(doc)
    path = rng.choice(paths)
    node = _get(doc, path)
    where = "/".join(map(str, path)) or "<root>"
    op = rng.randrange(11)
    if op == 0 and path:  # delete a key or an element
        parent = _get(doc, path[:-1])
        del parent[path[-1]]
        return doc, f"deleted {where}"
    if op == 1:  # a key twice
        dicts = [p for p in paths if isinstance(_get(doc, p), dict) and _get(doc, p)]
        if dicts:
            p = rng.choice(dicts)
            d = _get(doc, p)
            key = rng.choice(list(d))
            second = rng.choice([d[key], swapped_type(rng, d[key])])
            return _set(doc, p, Dup(d, key, second)), f"key {'/'.join(map(str, p + (key,)))} twice"
    if op == 2:  # type swap
        return _set(doc, path, swapped_type(rng, node)), f"type swap at {where}"
    if op == 3:  # odd numbers
        numbers = [p for p in paths if isinstance(_get(doc, p), (int, float)) and not isinstance(_get(doc, p), bool)]
        if numbers:
            p = rng.choice(numbers)
            value = odd_number(rng)
            return _set(doc, p, value), f"number at {'/'.join(map(str, p))} -> {getattr(value, 'text', value)!r}"
    if op == 4:  # deep nesting, often inside meta (kept verbatim) or another free field
        value = deep(rng)
        if isinstance(doc, dict) and rng.random() < 0.5:
            doc.setdefault("meta", {})
            if isinstance(doc["meta"], dict):
                doc["meta"]["deep"] = value
                return doc, f"meta/deep nested {len(value.text) // 2} levels"
        return _set(doc, path, value), f"{where} nested {len(value.text) // 2} levels"
    if op == 5:  # odd strings (invalid UTF-8 among them)
        strings = [p for p in paths if isinstance(_get(doc, p), str)]
        if strings:
            p = rng.choice(strings)
            value = odd_string(rng)
            return _set(doc, p, value), f"string at {'/'.join(map(str, p))} -> {getattr(value, 'text', value)!r:.40}"
    if op == 6:  # unknown field
        dicts = [p for p in paths if isinstance(_get(doc, p), dict)]
        p = rng.choice(dicts) if dicts else ()
        if isinstance(_get(doc, p), dict):
            _get(doc, p)[rng.choice(["zzz", "mass", "Format", "id "])] = rng.choice([1, "x", None, []])
            return doc, f"unknown field in {'/'.join(map(str, p)) or '<root>'}"
    if op == 7:  # swap two string values (ids, kinds, key-place names)
        strings = [p for p in paths if isinstance(_get(doc, p), str)]
        if len(strings) >= 2:
            a, b = rng.sample(strings, 2)
            va, vb = _get(doc, a), _get(doc, b)
            _set(doc, a, vb)
            _set(doc, b, va)
            return doc, f"swapped {'/'.join(map(str, a))} and {'/'.join(map(str, b))}"
    if op == 8:  # empty arrays and objects
        containers = [p for p in paths if isinstance(_get(doc, p), (list, dict))]
        if containers:
            p = rng.choice(containers)
            value = [] if isinstance(_get(doc, p), list) else {}
            return _set(doc, p, value), f"emptied {'/'.join(map(str, p)) or '<root>'}"
    if op == 9:  # an element repeated
        lists = [p for p in paths if isinstance(_get(doc, p), list) and _get(doc, p)]
        if lists:
            p = rng.choice(lists)
            lst = _get(doc, p)
            lst.insert(rng.randrange(len(lst) + 1), rng.choice(lst))
            return doc, f"element of {'/'.join(map(str, p))} repeated"
    if op == 10:  # a matrix made ragged, a number made a list and the like
        lists = [p for p in paths if isinstance(_get(doc, p), list) and _get(doc, p)]
        if lists:
            p = rng.choice(lists)
            _get(doc, p).pop()
            return doc, f"last element of {'/'.join(map(str, p))} dropped"
    return _set(doc, path, swapped_type(rng, node)), f"type swap at {where}"


def mutate_json(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    """Structural mutations mostly (1 to 3 of them), byte mutations sometimes."""
    if rng.random() < 0.25:
        return mutate_bytes(rng, data)
    doc = json.loads(data)
    what = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        doc, w = mutate_json_tree(rng, doc)
        what.append(w)
    return dump(doc), "; ".join(what)


# ---- YAML (token and line level: no YAML library needed) -----------------------

_SCALAR = re.compile(rb'"[^"\n]*"|-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?|\b(?:true|false|null)\b')
_FLOW_LIST = re.compile(rb"\[[^\[\]\n]*\]")
YAML_VALUES = [b'""', b"null", b"~", b"[]", b"{}", b"[1, 2]", b'"0.5"', b"'x'", b"-1", b"0", b"1e308", b"-1e308",
               b"1e400", b".nan", b".inf", b"-.inf", b"1" * 400, b"2147483648", b"18446744073709551617", b"true",
               b"&a 1", b"*a", b"!!binary aGk=", b'"\xff\xfe"', b'"a\\x00b"', b"x" * 5000, b"{a: 1}", b"|\n  text"]


def mutate_yaml(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    op = rng.randrange(8)
    lines = data.split(b"\n")
    if op == 0:
        return mutate_bytes(rng, data)
    if op == 1:  # a scalar swapped for another value (type, range, encoding)
        tokens = list(_SCALAR.finditer(data))
        m = rng.choice(tokens)
        value = rng.choice(YAML_VALUES)
        return data[:m.start()] + value + data[m.end():], f"scalar {m.group()!r} at {m.start()} -> {value[:30]!r}"
    if op == 2:  # a line (a key, an element) deleted
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i] + lines[i + 1:]), f"line {i + 1} deleted"
    if op == 3:  # a line doubled (a key twice, an element twice)
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i + 1] + [lines[i]] + lines[i + 1:]), f"line {i + 1} doubled"
    if op == 4:  # unknown field, at the indentation of a line with a key
        keyed = [i for i, ln in enumerate(lines) if re.match(rb"\s*(- )?[a-z_]+:", ln)]
        i = rng.choice(keyed)
        indent = re.match(rb"\s*", lines[i]).group().replace(b"-", b" ") + (b"  " if lines[i].lstrip().startswith(b"- ") else b"")
        return b"\n".join(lines[:i + 1] + [indent + b"zzz_unknown: 1"] + lines[i + 1:]), f"unknown key after line {i + 1}"
    lists = list(_FLOW_LIST.finditer(data))
    if op == 5 and lists:  # a flow list emptied, cut short or nested deeply
        m = rng.choice(lists)
        n = rng.choice([50, 3000, 20_000])  # yaml-cpp stops at 500; 100,000 only costs time
        value = rng.choice([b"[]", m.group()[:-1].rsplit(b",", 1)[0] + b"]", b"[" * n + b"]" * n,
                            m.group()[:-1] + b", 1]", b"[" + m.group() + b"]"])
        return data[:m.start()] + value + data[m.end():], f"flow list at {m.start()} -> {value[:30]!r}"
    quoted = [m for m in _SCALAR.finditer(data) if m.group().startswith(b'"')]
    if op == 6 and len(quoted) >= 2:  # two quoted strings (ids, names) swapped
        a, b = sorted(rng.sample(quoted, 2), key=lambda m: m.start())
        return (data[:a.start()] + b.group() + data[a.end():b.start()] + a.group() + data[b.end():],
                f"swapped {a.group()!r} and {b.group()!r}")
    # op 7, and what could not be done above: deep block nesting under a new key
    n = rng.choice([50, 2000, 20_000])
    block = b"\n".join(b"  " * i + b"- " for i in range(min(n, 200)))
    if n > 200:
        block = b"zzz: " + b"[" * n + b"]" * n
    else:
        block = b"zzz:\n" + block
    return data.rstrip(b"\n") + b"\n" + block + b"\n", f"nested {n} levels at the end"


# ---- URDF (XML structure) -----------------------------------------------------

XML_VALUES = ["", " ", "nan", "inf", "-inf", "1e400", "-1", "0", "1e308", "abc", "1 2", "1 2 3 4", "0 0 0",
              "-0.5 -0.5 -0.5", "1" * 400, "package://nowhere/x.stl", "file:///nonexistent.dae", "../../x.obj",
              "\u00e9", "x" * 5000]


def mutate_urdf(rng: random.Random, data: bytes) -> Tuple[bytes, str]:
    op = rng.randrange(9)
    if op == 0:
        return mutate_bytes(rng, data)
    root = ET.fromstring(data)
    elements = list(root.iter())
    parents = {c: p for p in elements for c in p}
    el = rng.choice(elements)
    what = ""
    if op == 1 and el is not root:  # an element deleted
        parents[el].remove(el)
        what = f"<{el.tag} {el.attrib.get('name', '')}> deleted"
    elif op == 2 and el is not root:  # an element doubled (a link or joint twice)
        p = parents[el]
        p.insert(list(p).index(el), el)
        what = f"<{el.tag} {el.attrib.get('name', '')}> doubled"
    elif op == 3 and el.attrib:  # an attribute dropped
        key = rng.choice(list(el.attrib))
        del el.attrib[key]
        what = f"{el.tag}@{key} deleted"
    elif op in (4, 5) and el.attrib:  # an attribute's value swapped
        key = rng.choice(list(el.attrib))
        el.attrib[key] = rng.choice(XML_VALUES)
        what = f"{el.tag}@{key} -> {el.attrib[key][:20]!r}"
    elif op == 6:  # two names swapped (a joint's parent and child, two links)
        named = [(e, k) for e in elements for k in ("name", "link") if k in e.attrib]
        if len(named) >= 2:
            (a, ka), (b, kb) = rng.sample(named, 2)
            a.attrib[ka], b.attrib[kb] = b.attrib[kb], a.attrib[ka]
            what = f"swapped {a.tag}@{ka} and {b.tag}@{kb}"
    elif op == 7:  # an unknown element or attribute
        if rng.random() < 0.5:
            ET.SubElement(el, "zzz_unknown", {"value": "1"})
            what = f"unknown element in <{el.tag}>"
        else:
            el.attrib["zzz"] = "1"
            what = f"unknown attribute on <{el.tag}>"
    if not what:  # op 8, and what could not be done above: deep nesting
        n = rng.choice([50, 150, 3000, 100_000])
        text = ET.tostring(root)
        i = text.index(b">") + 1
        return text[:i] + b"<a>" * n + b"</a>" * n + text[i:], f"{n} nested elements"
    text = ET.tostring(root)
    if rng.random() < 0.2:  # and an invalid byte in a name
        text = text.replace(b'name="', b'name="\xff', 1)
        what += "; invalid UTF-8 in a name"
    return text, what
