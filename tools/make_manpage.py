#!/usr/bin/python3
"""make_manpage.py DUALCONTACT > dualcontact.1: the manual page, made from
the program's own --help and --print-parameters, so that it cannot say
other than the program (installed by cmake --install, read with
`man dualcontact`)."""
import subprocess
import sys

program = sys.argv[1]


def output(*args):
    return subprocess.run([program, *args], capture_output=True, text=True, check=True).stdout


def verbatim(text):
    """Lines as they are: roff's escape character doubled, and a line that
    starts with a control character ('.' or "'") guarded."""
    lines = []
    for line in text.rstrip("\n").splitlines():
        line = line.replace("\\", "\\e")
        lines.append("\\&" + line if line[:1] in (".", "'") else line)
    return ".nf\n" + "\n".join(lines) + "\n.fi\n"


version = output("--version").split()[1] if output("--version").split() else ""
usage = output("--help")
print(f'.TH DUALCONTACT 1 "" "dualcontact {version}" "User Commands"')
print(".SH NAME\ndualcontact \\- contact of an elastic body and a stamp, by the dual and primal iterations")
print(".SH SYNOPSIS\n.B dualcontact\n[\\fIoptions\\fR] \\fISCENE.prm\\fR")
print(".SH DESCRIPTION")
print(verbatim(usage), end="")
print(".SH SCENE ENTRIES\nEvery entry of a scene file, with its default, unit, allowed values and meaning:")
print(verbatim(output("--print-parameters", "prm")), end="")
print(".SH SEE ALSO\nREADME.md and doc/ of the dualcontact sources.")
