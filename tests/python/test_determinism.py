"""Regression (issue 14, items 13 and 18): one process runs many commands (Python calls,
batch lines), so no command may leave state that changes the next one's answer -- GiNaC's
own term order follows symbol creation order, and Digits, the limits, the compact-JSON
mode and the deadline are process-wide. Every case of tests/cases/*.json is run twice in
one process, the second time after all the others, in every format; the outputs must be
identical, and equal to a fresh process's."""
import glob
import json
import os
import subprocess
import sys

import sdomain

HERE = os.path.dirname(os.path.abspath(__file__))
from checks import check, failures  # noqa: E402 - tests/python/checks.py


cases = []
for path in sorted(glob.glob(os.path.join(HERE, "..", "cases", "*.json"))):
    for case in json.load(open(path, encoding="utf-8"))["cases"]:
        args = case["args"]
        if args[0] in ("plot", "batch", "tour") or "-" in args:
            continue
        cases.append(args)


def run(args, fmt):
    status, out, err = sdomain._sdomain.run(list(args) + ["--timeout", "0", "--format", fmt])
    return status, out, err


formats = ["json", "text", "latex"]
first = {(tuple(a), f): run(a, f) for a in cases for f in formats}
# state-changing commands in between: failures, limits, raised precision
for noisy in (["tf", "(s+1"], ["routh", "s^300+1", "--limit", "degree=10"],
              ["roots", "s^7+3*s+1", "--verify"], ["stability", "K/(s+1)", "--assume", "I>0"]):
    sdomain._sdomain.run(noisy)
for (args, fmt), want in first.items():
    got = run(args, fmt)
    check(got == want, f"{' '.join(args)} --format {fmt}: differs when run again in the same process")

# a fresh process gives the same JSON as the long-lived one (sampled: every fifth case)
bin_dir = os.environ.get("SDOMAIN_BIN")
if bin_dir:
    for args in cases[::5]:
        p = subprocess.run([bin_dir, *args, "--timeout", "0", "--format", "json"],
                           capture_output=True, text=True)
        check((p.returncode, p.stdout) == first[(tuple(args), "json")][:2],
              f"{' '.join(args)}: the CLI and the module disagree")

print(f"{len(cases)} cases x {len(formats)} formats")
if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("all passed")
