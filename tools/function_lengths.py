#!/usr/bin/python3
"""List the longest function bodies in the library (include/, source/, app/)
and fail if a file is longer than --max-file-lines or a function longer than
--max-function-lines. A function body is a brace block opened after a ')'
(possibly followed by const/override/noexcept or an initializer list) that
is not a control statement; lambdas count toward the function around them."""
import argparse
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do)\s*\(.*\)\s*$|\belse\s*$|\btry\s*$")


def strip(text):
    """Remove comments, character and string literals, keeping the line structure."""
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r"'(\\.|[^'\\\n])'", "' '", text)  # char literals: '{', '"'
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r'"(\\.|[^"\\\n])*"', '""', text)


def functions(path):
    lines = strip(open(path).read()).split("\n")
    depth, stack, found = 0, [], []
    for number, line in enumerate(lines, 1):
        for i, ch in enumerate(line):
            if ch == "{":
                before = (" ".join(lines[max(0, number - 4):number - 1]) + " " + line[:i]).rstrip()
                is_function = (re.search(r"\)\s*(const|override|noexcept|final|mutable|\s)*$", before)
                               or re.search(r"\)\s*:\s*[^;{}]*$", before)) \
                    and not CONTROL.search(before) and not re.search(r"\]\s*\([^)]*\)\s*(mutable\s*)?$", before)
                inside_function = any(kind for kind, _ in stack)
                stack.append((bool(is_function) and not inside_function, number))
                depth += 1
            elif ch == "}" and stack:
                kind, start = stack.pop()
                if kind:
                    found.append((number - start + 1, start))
    return found


parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--max-function-lines", type=int, default=80)
parser.add_argument("--max-file-lines", type=int, default=400)
parser.add_argument("--show", type=int, default=10)
args = parser.parse_args()
rows, files = [], []
for folder in ("include", "source", "app"):
    for root, _, names in os.walk(os.path.join(TOP, folder)):
        for name in names:
            if name.endswith((".h", ".cc")):
                path = os.path.join(root, name)
                relative = os.path.relpath(path, TOP)
                files.append((sum(1 for _ in open(path)), relative))
                rows += [(length, f"{relative}:{start}") for length, start in functions(path)]
rows.sort(reverse=True)
files.sort(reverse=True)
print(f"longest files: " + ", ".join(f"{p} {n}" for n, p in files[:3]))
print("longest functions:")
for length, where in rows[:args.show]:
    print(f"  {length:4d} lines  {where}")
bad = [r for r in rows if r[0] > args.max_function_lines] + \
      [f for f in files if f[0] > args.max_file_lines]
if bad:
    print("over the limits:", bad)
sys.exit(1 if bad else 0)
