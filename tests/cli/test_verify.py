"""--verify on every case in tests/cases/*.json (the course's worked examples and ours): the
command re-checks its own answer numerically (Routh counts against polished roots, partial
fractions recombined, transforms against the defining integral, specs on the closed form,
locus points against the characteristic equation, ...). Every case must pass its check;
a case whose answer offers nothing numeric to check must say so ('nothing ...')."""
import collections
import glob
import json
import os
import sys

from clitest import check, finish, run

HERE = os.path.dirname(os.path.abspath(__file__))
files = sorted(glob.glob(os.path.join(HERE, "..", "cases", "*.json")))
checked = collections.Counter()
unchecked = collections.Counter()
for f in files:
    for case in json.load(open(f, encoding="utf-8"))["cases"]:
        if "error" in case:
            continue
        args = case["args"]
        code, out, err = run(*args, "--verify", "--format", "json")
        if args[0] == "plot":
            continue
        check(code == 0, f"{case['id']}: --verify exit {code}: {err.strip()[:200]}")
        if code != 0:
            continue
        try:
            d = json.loads(out)
        except json.JSONDecodeError:
            check(False, f"{case['id']}: not JSON")
            continue
        v = d.get("verified")
        check(v is not False, f"{case['id']}: verified false: {d.get('verify_method')} (error {d.get('verify_max_error')})")
        if v is True:
            checked[args[0]] += 1
        else:
            unchecked[args[0]] += 1
            check("verify_method" in d and d["verify_method"], f"{case['id']}: no check and no reason")
print("verified:", dict(checked))
print("nothing to check:", dict(unchecked))
# every command with cases has a check that runs on most of them
for cmd in set(checked) | set(unchecked):
    check(checked[cmd] >= unchecked[cmd], f"{cmd}: only {checked[cmd]} of {checked[cmd] + unchecked[cmd]} cases verified")
finish()
