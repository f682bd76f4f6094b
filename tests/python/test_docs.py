"""Docstrings (issue 18 item 8): every public function, class and method of the package has
one, each command function's docstring shows its example as a Python call, and those calls
run (the command's example, converted from its CLI form, is a valid call)."""
import inspect
import sys

import sdomain

from checks import check, failures  # noqa: E402 - tests/python/checks.py


names = sorted(sdomain.__all__)
check(len(names) > 30, f"the package exports its API ({len(names)} names)")
for name in names:
    obj = getattr(sdomain, name, None)
    check(obj is not None, f"{name} is in __all__ but missing")
    if obj is None or not callable(obj):
        continue
    doc = inspect.getdoc(obj) or ""
    check(len(doc) > 40, f"{name} has a docstring")
    if inspect.isclass(obj):
        for attr, member in vars(obj).items():
            if attr.startswith("_") or not (inspect.isfunction(member) or isinstance(member, property)):
                continue
            check(len(inspect.getdoc(member) or "") > 10, f"{name}.{attr} has a docstring")

# the command functions: the example of each runs as written
ran = 0
for name in sdomain.commands():
    fn = getattr(sdomain, name)
    examples = [l.strip()[4:] for l in (fn.__doc__ or "").splitlines()
                if l.strip().startswith(">>> ") and "sdomain." in l]
    if name != "plot":
        check(examples, f"sdomain.{name} shows an example")
    for code in examples[:1]:
        try:
            exec(code, {"sdomain": sdomain})
            ran += 1
        except Exception as e:  # noqa: BLE001 - any failure of a documented example
            check(False, f"the example of sdomain.{name} runs: {code}: {type(e).__name__}: {e}")
check(ran >= 15, f"the examples ran ({ran})")

# the examples in the modules' docstrings give what they say (doctest)
import doctest  # noqa: E402
import importlib  # noqa: E402

for module in ("sdomain", "sdomain._expr", "sdomain._tf", "sdomain._laplace", "sdomain._sampling", "sdomain._hurwitz"):
    m = importlib.import_module(module)
    result = doctest.testmod(m, extraglobs={"sdomain": sdomain, "np": __import__("numpy")}, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
                             verbose=False, report=False)
    check(result.failed == 0, f"doctest {module}: {result.failed} of {result.attempted} examples failed")

print("all passed" if not failures else f"{len(failures)} failed")
sys.exit(1 if failures else 0)
