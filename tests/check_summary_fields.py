#!/usr/bin/python3
"""Checks of what a run records (tests/cli/run_record.prm, grid_edge_warning.prm).

  check_summary_fields.py DIR [keys=a,b] [lacks=a,b] [no-warnings] [warning=TEXT] [warning-code=CODE]
      [log-starts=TEXT] [profile-has=a,b] [profile-lacks=a,b]
      [vtu-has=a,b] [vtu-lacks=a,b]
"""
import sys
import dualcontact

d = sys.argv[1]
summary = dualcontact.load_summary(f"{d}/summary.json")
header = open(f"{d}/profile_final.csv").readline().strip().split(",")
bad = []
for arg in sys.argv[2:]:
    what, _, value = arg.partition("=")
    items = [v for v in value.split(",") if v]
    if what == "keys":
        bad += [f"summary lacks {k}" for k in items if not summary.get(k)]
    elif what == "lacks":
        bad += [f"summary has {k}" for k in items if k in summary]
    elif what == "no-warnings":
        if summary.get("warnings") != []:
            bad.append(f"warnings {summary.get('warnings')!r}, expected []")
    elif what == "warning":
        if not any(value in w for w in dualcontact.warning_messages(summary)):
            bad.append(f"no warning mentions {value!r}: {summary.get('warnings')!r}")
    elif what == "warning-code":
        if value not in [w.get("code") for w in summary.get("warnings", [])]:
            bad.append(f"no warning has the code {value!r}: {summary.get('warnings')!r}")
    elif what == "log-starts":
        if not open(f"{d}/log.txt").read().startswith(value):
            bad.append(f"log.txt does not start with {value!r}")
    elif what in ("profile-has", "profile-lacks"):
        for column in items:
            if (column in header) != (what == "profile-has"):
                bad.append(f"profile_final.csv {'lacks' if what == 'profile-has' else 'has'} {column}")
    elif what in ("vtu-has", "vtu-lacks"):
        vtu = open(f"{d}/surface.vti").read()
        for field in items:
            if (f'Name="{field}"' in vtu) != (what == "vtu-has"):
                bad.append(f"surface.vti {'lacks' if what == 'vtu-has' else 'has'} {field}")
    else:
        bad.append(f"unknown check {arg}")
print("\n".join(bad) if bad else "all recorded as expected")
sys.exit(1 if bad else 0)
