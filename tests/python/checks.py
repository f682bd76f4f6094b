"""The Python tests' helpers: `check(cond, what)` records (and prints) a failure instead of
stopping at the first (each test ends with `sys.exit(1 if failures else 0)`); `raises(exc,
fn, ...)` is the exception fn raised (None when it raised none)."""
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


def raises(exc, fn, *args, **kw):
    try:
        fn(*args, **kw)
    except exc as e:
        return e
    return None
