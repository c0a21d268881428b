#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""ABI symbol check (TAP): exported symbols == version script == QF_API declarations.

Usage: check_symbols.py --shared LIB.so --static LIB.a --map libquasifluid.map
                        --headers DIR --abi-version N [--nm nm] [--readelf readelf]
       check_symbols.py --self-test

Only the Python standard library is used. Each check is one TAP line, so that a failure
says which set of names disagrees with which.
"""
import argparse
import os
import re
import subprocess
import sys

PREFIX = "qf_"
# Globals the compiler itself adds to instrumented objects (AddressSanitizer's ODR
# indicators, one per instrumented global variable): not names the library chose.
COMPILER_GENERATED = re.compile(r"^__odr_asan[._]")


def strip_comments(text):
    """Removes /* */ and // comments, keeping string literals and line structure."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j) or " ")
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def strip_preprocessor(text):
    """Drops preprocessor directives, including their backslash-continued lines."""
    lines = text.split("\n")
    out, continued = [], False
    for line in lines:
        directive = continued or line.lstrip().startswith("#")
        continued = directive and line.rstrip().endswith("\\")
        out.append("" if directive else line)
    return "\n".join(out)


def top_level_declarations(text):
    """Splits C text into top-level declarations: yields (text, is_definition).

    A declaration ends at ';' at brace depth 0. A brace block whose head ends with ')' is a
    function definition and ends the declaration at its '}'. `extern "C" {` and its stray
    closing brace (the __cplusplus guard) are transparent.
    """
    text = re.sub(r'extern\s*"C"\s*\{', " ", text)
    current, depth, head = [], 0, None
    for c in text:
        if depth == 0 and c == "}":
            continue  # closing brace of extern "C"
        if c == "{":
            if depth == 0:
                head = "".join(current).strip()
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0 and head is not None and head.endswith(")"):
                yield head, True
                current, head = [], None
                continue
        if depth == 0 and c == ";":
            decl = "".join(current).strip()
            if decl:
                yield decl, False
            current, head = [], None
            continue
        current.append(c)
    rest = "".join(current).strip()
    if rest:
        yield rest, False


def function_name(decl):
    """Name of the function a declaration declares, or None for anything else."""
    body = re.sub(r"\{.*\}", " ", decl, flags=re.S)  # struct/enum bodies
    body = re.sub(r"__attribute__\s*\(\(.*?\)\)", " ", body, flags=re.S)
    if re.match(r"\s*typedef\b", body):
        return None
    m = re.search(r"([A-Za-z_]\w*)\s*\(", body)
    if not m:
        return None
    return m.group(1)


def header_functions(headers_dir):
    """(exported, problems): the names declared with QF_API, and rule violations."""
    exported, problems = {}, []
    for fname in sorted(os.listdir(headers_dir)):
        if not fname.endswith(".h"):
            continue
        path = os.path.join(headers_dir, fname)
        with open(path, encoding="utf-8") as f:
            text = strip_preprocessor(strip_comments(f.read()))
        for decl, is_definition in top_level_declarations(text):
            tokens = set(re.findall(r"[A-Za-z_]\w*", decl))
            name = function_name(decl)
            has_api = "QF_API" in tokens
            is_static = "static" in tokens or "inline" in tokens
            if is_definition or is_static:
                if has_api:
                    problems.append(f"{fname}: {name}: static/inline but marked QF_API")
                continue
            if name is None:
                if has_api:
                    problems.append(f"{fname}: QF_API on something that is not a function: "
                                    + " ".join(decl.split())[:80])
                continue
            if not has_api:
                problems.append(f"{fname}: {name}: public function declared without QF_API")
                continue
            if name in exported:
                problems.append(f"{fname}: {name}: declared twice (also in {exported[name]})")
            exported[name] = fname
    return exported, problems


def map_globals(map_path):
    """{symbol: node} of the version script's global names, and rule violations."""
    with open(map_path, encoding="utf-8") as f:
        text = strip_comments(f.read())
    text = re.sub(r"#[^\n]*", " ", text)
    symbols, problems = {}, []
    for m in re.finditer(r"([A-Za-z_][\w.]*)\s*\{(.*?)\}\s*([A-Za-z_][\w.]*)?\s*;", text, re.S):
        node, body = m.group(1), m.group(2)
        section = None
        for item in re.split(r";", body):
            item = item.strip()
            label = re.match(r"(global|local)\s*:\s*(.*)", item, re.S)
            if label:
                section, item = label.group(1), label.group(2).strip()
            if not item or section != "global":
                continue
            if re.search(r"[*?\[]", item):
                problems.append(f"{node}: wildcard '{item}' in global (list names one by one)")
            elif item in symbols:
                problems.append(f"{item}: in both {symbols[item]} and {node}")
            else:
                symbols[item] = node
    if not symbols:
        problems.append(f"{map_path}: no global symbols found")
    return symbols, problems


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def shared_exports(nm, lib):
    """{symbol: version node} of the defined dynamic symbols (version nodes themselves are
    absolute 'A' symbols and are skipped)."""
    out = {}
    for line in run([nm, "-D", "--defined-only", lib]).splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        kind, name = parts[-2], parts[-1]
        if kind == "A":
            continue
        sym, _, version = name.partition("@")
        out[sym] = version.lstrip("@")
    return out


def static_globals(nm, archive):
    names = set()
    for line in run([nm, "-g", "--defined-only", archive]).splitlines():
        parts = line.split()
        if len(parts) >= 2 and not line.endswith(":"):
            names.add(parts[-1])
    return names


def soname(readelf, lib):
    m = re.search(r"\(SONAME\).*\[(.*)\]", run([readelf, "-d", lib]))
    return m.group(1) if m else None


class Tap:
    def __init__(self):
        self.lines, self.count, self.failed = [], 0, 0

    def check(self, ok, description, details=()):
        self.count += 1
        self.lines.append(f"{'ok' if ok else 'not ok'} {self.count} - {description}")
        if not ok:
            self.lines.extend(f"#   {d}" for d in details)
            self.failed += 1

    def finish(self):
        print(f"1..{self.count}")
        print("\n".join(self.lines))
        return 1 if self.failed else 0


def diff_details(a_name, a, b_name, b):
    return ([f"in {a_name}, not in {b_name}: {s}" for s in sorted(set(a) - set(b))]
            + [f"in {b_name}, not in {a_name}: {s}" for s in sorted(set(b) - set(a))])


SELF_TEST_HEADER = r"""
/* QF_API int qf_in_comment(void); */
// QF_API int qf_in_line_comment(void);
#define QF_FAKE(X) \
    QF_API int qf_in_macro(void); \
    X
#ifdef __cplusplus
extern "C" {
#endif
typedef int (*qf_callback_fn)(void *user);
typedef struct qf_thing { size_t struct_size; int (*fn)(int); } qf_thing;
enum qf_flags { QF_A = 1 << 0, QF_B = 2 };
QF_API qf_status
qf_multi_line(qf_thing *thing,
              const char *name,
              double value);
QF_API const char *qf_pointer_return(void);
QF_API __attribute__((deprecated)) int qf_with_attribute(void);
static inline int qf_helper(qf_thing *t) { if (t) { return 1; } return 0; }
QF_API static inline int qf_bad_inline(void) { return 0; }
int qf_missing_api(int x);
QF_API extern int qf_variable;
#ifdef __cplusplus
}
#endif
"""

SELF_TEST_MAP = """
/* comment { not a node } */
NODE_0.1 {
  global:
    qf_a;
    qf_b;
  local:
    *;
};
NODE_0.2 {
  global: qf_c; qf_a; qf_w*;
} NODE_0.1;
"""


def self_test():
    """Runs the parsers on tricky input (multi-line declarations, comments, macros,
    static inline, missing QF_API, wildcards): the checks above must be able to fail."""
    import tempfile
    tap = Tap()
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "tricky.h"), "w", encoding="utf-8") as f:
            f.write(SELF_TEST_HEADER)
        with open(os.path.join(d, "tricky.map"), "w", encoding="utf-8") as f:
            f.write(SELF_TEST_MAP)
        names, problems = header_functions(d)
        symbols, map_problems = map_globals(os.path.join(d, "tricky.map"))
    want = {"qf_multi_line", "qf_pointer_return", "qf_with_attribute"}
    tap.check(set(names) == want, "header parser finds exactly the QF_API functions",
              [f"found {sorted(names)}"])
    text = "\n".join(problems)
    tap.check("qf_bad_inline: static/inline but marked QF_API" in text,
              "header parser flags QF_API on a static inline function", problems)
    tap.check("qf_missing_api: public function declared without QF_API" in text,
              "header parser flags a function without QF_API", problems)
    tap.check("not a function" in text, "header parser flags QF_API on a variable", problems)
    tap.check(len(problems) == 3 and "qf_helper" not in text,
              "header parser accepts a plain static inline helper", problems)
    tap.check(set(symbols) == {"qf_a", "qf_b", "qf_c"} and symbols["qf_c"] == "NODE_0.2",
              "map parser reads the global names of every node", [f"found {symbols}"])
    mtext = "\n".join(map_problems)
    tap.check("qf_a: in both NODE_0.1 and NODE_0.2" in mtext and "wildcard" in mtext,
              "map parser flags duplicates and wildcards", map_problems)
    return tap.finish()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--self-test", action="store_true",
                   help="check the parsers on built-in tricky input, then exit")
    p.add_argument("--shared")
    p.add_argument("--static")
    p.add_argument("--map")
    p.add_argument("--headers")
    p.add_argument("--abi-version", type=int)
    p.add_argument("--nm", default="nm")
    p.add_argument("--readelf", default="readelf")
    a = p.parse_args()
    if a.self_test:
        return self_test()
    if None in (a.shared, a.static, a.map, a.headers, a.abi_version):
        p.error("--shared, --static, --map, --headers and --abi-version are required")

    tap = Tap()
    headers, header_problems = header_functions(a.headers)
    tap.check(not header_problems, "public headers: every public function is QF_API, "
              "no static inline helper is", header_problems)
    mapped, map_problems = map_globals(a.map)
    tap.check(not map_problems, "version script: explicit names, each in one node", map_problems)
    exports = shared_exports(a.nm, a.shared)

    tap.check(set(exports) == set(mapped), "exported symbols == version script globals",
              diff_details("the .so", exports, "the map", mapped))
    tap.check(set(mapped) == set(headers), "version script globals == QF_API declarations",
              diff_details("the map", mapped, "the headers", headers))
    wrong_node = [f"{s}: exported in '{v}', map says '{mapped[s]}'"
                  for s, v in sorted(exports.items()) if s in mapped and v != mapped[s]]
    tap.check(not wrong_node, "every export carries the version node the map gives it",
              wrong_node)
    leaks = sorted(s for s in exports if not s.startswith(PREFIX))
    tap.check(not leaks and bool(exports),
              f"every exported symbol has the {PREFIX} prefix", leaks or
              ([] if exports else ["the library exports nothing"]))

    expected = f"libquasifluid.so.{a.abi_version}"
    found = soname(a.readelf, a.shared)
    tap.check(found == expected, f"SONAME is {expected}", [f"found: {found}"])

    has_static = os.path.isfile(a.static)
    tap.check(has_static, "the static library exists", [a.static])
    if has_static:
        statics = static_globals(a.nm, a.static)
        static_leaks = sorted(s for s in statics
                              if not s.startswith(PREFIX) and not COMPILER_GENERATED.match(s))
        tap.check(not static_leaks, f"every global symbol of the static library has the "
                  f"{PREFIX} prefix (no clash with the host's names)", static_leaks)
        missing = sorted(set(headers) - statics)
        tap.check(not missing, "the static library defines every QF_API function", missing)
    return tap.finish()


if __name__ == "__main__":
    sys.exit(main())
