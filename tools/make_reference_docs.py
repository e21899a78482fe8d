#!/usr/bin/python3
"""The reference pages generated from the program itself:

- doc/parameters.md, every scene entry (`dualcontact --print-parameters
  json`): its section, default, allowed values and description;
- the schema block of doc/summary.md (`dualcontact --summary-schema`).

  make_reference_docs.py PROGRAM          rewrite both pages
  make_reference_docs.py PROGRAM --check  exit 1, naming the page, where
                                          a page is not what PROGRAM prints
"""
import argparse
import json
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PARAMETERS = os.path.join(TOP, "doc", "parameters.md")
SUMMARY = os.path.join(TOP, "doc", "summary.md")
BEGIN, END = "<!-- schema: begin -->", "<!-- schema: end -->"

HEADER = """# Scene reference

Every entry a scene file may set, by subsection, with its default, the
values it takes and what it means. Units in brackets: [L] a length, [S] a
stress ([S L^2] a force), [-] none (doc/conventions.md, "Units"). Made from the
program by `tools/make_reference_docs.py build/dualcontact` (`make docs`);
`dualcontact --print-parameters` prints the same as a parameter file with
comments. A test (`doc/reference_current`) fails when this page and the
program differ.
"""


def allowed(pattern):
    """deal.II's pattern description, as a reader would say it."""
    text = pattern.strip("[]").strip()
    kind, _, rest = text.partition(" ")
    rest = rest.strip()
    if kind == "Selection":
        return " \\| ".join(f"`{v}`" for v in rest.split("|") if v.strip())
    if kind in ("Double", "Integer"):
        span = rest.replace(" (inclusive)", "").replace("range ", "")
        span = span.replace("MAX_DOUBLE", "inf").replace("MAX_INT", "inf").replace("2147483647", "inf")
        low, _, high = span.partition("...")
        word = "a number" if kind == "Double" else "an integer"
        if low.startswith("-inf") and high.startswith("inf"):
            return word
        if high.startswith("inf"):
            return f"{word} >= {low}"
        return f"{word} in [{low}, {high}]"
    if kind == "List":
        return "a comma-separated list"
    if kind in ("Bool",):
        return "`true` \\| `false`"
    if kind == "Anything":
        return "text"
    if kind in ("FileName", "DirectoryName"):
        return "a path"
    return text


def cell(text):
    return " ".join(text.split()).replace("|", "\\|")


def parameter_page(program):
    tree = json.loads(subprocess.run([program, "--print-parameters", "json"], check=True,
                                     capture_output=True, text=True).stdout)
    lines = [HEADER]

    def walk(node, path):
        entries = {k: v for k, v in node.items() if isinstance(v, dict) and "default_value" in v}
        sections = {k: v for k, v in node.items() if isinstance(v, dict) and "default_value" not in v}
        if entries:
            lines.extend([f"## {'/'.join(path)}", "", "| entry | default | values | meaning |",
                          "|---|---|---|---|"])
            for name in sorted(entries):
                e = entries[name]
                default = f"`{e['default_value']}`" if e["default_value"] != "" else "(empty)"
                lines.append(f"| `{name}` | {default} | {allowed(e['pattern_description'])} | "
                             f"{cell(e['documentation'])} |")
            lines.append("")
        for name in sorted(sections):
            walk(sections[name], path + [name])

    walk(tree, [])
    return "\n".join(lines).rstrip("\n") + "\n"


def summary_page(program):
    schema = subprocess.run([program, "--summary-schema"], check=True, capture_output=True,
                            text=True).stdout.strip("\n")
    text = open(SUMMARY).read()
    before, rest = text.split(BEGIN, 1)
    _, after = rest.split(END, 1)
    return before + BEGIN + "\n" + schema + "\n" + END + after


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    pages = {PARAMETERS: parameter_page(args.program), SUMMARY: summary_page(args.program)}
    stale = []
    for path, text in pages.items():
        current = open(path).read() if os.path.exists(path) else ""
        if current == text:
            continue
        if args.check:
            stale.append(os.path.relpath(path, TOP))
        else:
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
            print("wrote", os.path.relpath(path, TOP))
    if stale:
        sys.exit(f"{', '.join(stale)}: not what the program prints; regenerate with `make docs` "
                 "(tools/make_reference_docs.py build/dualcontact)")
    if args.check:
        print("doc/parameters.md and doc/summary.md's schema are the program's")


main()
