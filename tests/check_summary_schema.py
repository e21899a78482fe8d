#!/usr/bin/python3
"""summary.json against its document, doc/summary.md.

  check_summary_schema.py --doc doc/summary.md --program build/dualcontact
      the document's schema block is what `dualcontact --summary-schema`
      prints (the program and its document agree);
  check_summary_schema.py --doc doc/summary.md SUMMARY.json ...
      each summary has only the documented sections, each key in the section
      the document puts it in, a value of the documented kind (text, bool,
      count, or a number for a unit), and warnings with documented codes.
"""
import argparse
import json
import re
import subprocess
import sys

BEGIN, END = "<!-- schema: begin -->", "<!-- schema: end -->"


def schema_block(doc_text):
    if BEGIN not in doc_text or END not in doc_text:
        sys.exit(f"the document lacks the markers {BEGIN} ... {END}")
    return doc_text.split(BEGIN, 1)[1].split(END, 1)[0].strip("\n")


def parse_schema(block):
    """{section: {key: unit}} and the set of warning codes."""
    sections, codes, current = {}, set(), None
    for line in block.splitlines():
        heading = re.match(r"^### (\w+)$", line)
        if heading:
            current = heading.group(1)
            if current != "warnings":
                sections[current] = {}
            continue
        row = re.match(r"^\| `([a-z0-9_]+)` \| ([^|]*) \|", line)
        if row and current == "warnings":
            codes.add(row.group(1))
        elif row and current:
            sections[current][row.group(1)] = row.group(2).strip()
    return sections, codes


def kind_problem(unit, value):
    if unit == "text":
        return None if isinstance(value, str) else "not a text"
    if unit == "bool":
        return None if isinstance(value, bool) else "not true/false"
    if unit == "count":
        return None if isinstance(value, int) and not isinstance(value, bool) else "not a count"
    if value is None:  # a number that was not finite
        return None
    return None if isinstance(value, (int, float)) and not isinstance(value, bool) else "not a number"


def check_summary(path, sections, codes):
    bad = []
    summary = json.load(open(path))
    for name, members in summary.items():
        if name == "units":
            written = {k: v for s in summary.values() if isinstance(s, dict) for k, v in s.items()}
            for key, unit in members.items():
                documented = [sections[s][key] for s in sections if key in sections[s]]
                if key not in written or not documented or documented[0] != unit:
                    bad.append(f"units.{key} = {unit!r}: not a written key with that documented unit")
            continue
        if name == "warnings":
            for w in members:
                if not isinstance(w, dict) or set(w) != {"code", "message"}:
                    bad.append(f"warning {w!r} is not {{code, message}}")
                elif w["code"] not in codes:
                    bad.append(f"warning code {w['code']!r} is not documented")
            continue
        if name not in sections:
            bad.append(f"section {name!r} is not documented")
            continue
        for key, value in members.items():
            if key not in sections[name]:
                where = [s for s in sections if key in sections[s]]
                bad.append(f"{name}.{key} is not documented" +
                           (f" (the document puts it in {where[0]})" if where else ""))
                continue
            problem = kind_problem(sections[name][key], value)
            if problem:
                bad.append(f"{name}.{key} = {value!r}: {problem} ({sections[name][key]})")
    if "warnings" not in summary:
        bad.append("no warnings list")
    return [f"{path}: {b}" for b in bad]


parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--doc", required=True)
parser.add_argument("--program")
parser.add_argument("summaries", nargs="*")
args = parser.parse_args()
block = schema_block(open(args.doc).read())

if args.program:
    printed = subprocess.run([args.program, "--summary-schema"], check=True, capture_output=True,
                             text=True).stdout.strip("\n")
    if printed != block:
        import difflib
        print("\n".join(difflib.unified_diff(block.splitlines(), printed.splitlines(),
                                             "doc/summary.md", "dualcontact --summary-schema",
                                             lineterm="")))
        sys.exit("doc/summary.md's schema differs from the program's: paste "
                 "`dualcontact --summary-schema` between its markers")
    print("doc/summary.md holds the program's schema")

sections, codes = parse_schema(block)
problems = []
for path in args.summaries:
    problems += check_summary(path, sections, codes)
print("\n".join(problems) if problems else f"{len(args.summaries)} summaries follow the document")
sys.exit(1 if problems else 0)
