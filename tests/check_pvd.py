#!/usr/bin/python3
"""fields.pvd in DIR lists the field files of the iterations asked for and
then the final fields at the last iteration (summary.json's count), each
file present and, for a .pvtu record, each of its pieces too.

  check_pvd.py DIR N1,N2,... [NAME,...]
      N: the iterations written besides the final one; NAME: fields every
      listed record must carry
"""
import os
import re
import sys
import dualcontact

d, wanted = sys.argv[1], [int(n) for n in sys.argv[2].split(",") if n]
names = [n for n in (sys.argv[3] if len(sys.argv) > 3 else "").split(",") if n]
text = open(os.path.join(d, "fields.pvd")).read()
entries = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]
last = dualcontact.load_summary(os.path.join(d, "summary.json"))["iterations"]
bad = []
steps = [t for t, _ in entries]
if steps != [float(n) for n in wanted if n < last] + [float(last)]:
    bad.append(f"timesteps {steps}, expected {wanted} and the last iteration {last}")
for _, name in entries:
    path = os.path.join(d, name)
    if not os.path.exists(path):
        bad.append(f"{name} is listed but missing")
        continue
    record = open(path).read()
    bad += [f"{name} lacks the field {n}" for n in names if f'Name="{n}"' not in record]
    if name.endswith(".pvtu"):
        for piece in re.findall(r'<Piece Source="([^"]+)"', record):
            if not os.path.exists(os.path.join(d, piece)):
                bad.append(f"{name} names the missing piece {piece}")
print("\n".join(bad) if bad else f"fields.pvd lists {len(entries)} whole field records")
sys.exit(1 if bad else 0)
