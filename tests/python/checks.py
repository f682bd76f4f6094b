"""The Python tests' helper: `check(cond, what)` records (and prints) a failure instead of
stopping at the first; each test ends with `sys.exit(1 if failures else 0)`."""
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)
