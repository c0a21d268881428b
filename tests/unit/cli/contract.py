# SPDX-License-Identifier: GPL-3.0-or-later
"""The --json contract the command-line tests share: the keys a document lists between
<!-- block --> markers (`- name: type` lines, in order), and the check of a value against its
documented type."""
import math
import os
import re


def documented_keys(path, block):
    """(name, type) of the `- name: type` lines between the <!-- block --> markers of path."""
    text = open(path, encoding="utf-8").read()
    m = re.search(rf"<!-- {block} -->(.*?)<!-- /{block} -->", text, re.S)
    assert m, f"{os.path.basename(path)} has no {block} block"
    return re.findall(r"^- `([a-z0-9_]+)`: (\w+)", m.group(1), re.M)


def check_type(key, kind, value):
    """Types: integer (non-negative JSON integer), number (finite), nullable (a number or
    null), string (non-empty), array, object."""
    if kind == "integer":
        assert isinstance(value, int) and not isinstance(value, bool) and value >= 0, (key, value)
    elif kind == "number":
        assert isinstance(value, (int, float)) and not isinstance(value, bool), (key, value)
        assert math.isfinite(value), (key, value)
    elif kind == "nullable":  # a number, or null where the model cannot know the value
        assert value is None or isinstance(value, (int, float)), (key, value)
    elif kind == "string":
        assert isinstance(value, str) and value, (key, value)
    elif kind == "array":
        assert isinstance(value, list), (key, value)
    elif kind == "object":
        assert isinstance(value, dict), (key, value)
    else:
        raise AssertionError(f"unknown documented type {kind} for {key}")
