"""The documented limits: each refusal names the limit and how to raise it, --limit raises
it for one command only (a batch line's --limit does not leak into the next line)."""
import json

from clitest import check, finish, run

cases = [
    (["tf", "(s+1)^250"], "degree", "--limit", "degree=300"),
    (["tf", "s^1200"], "exponent", "--limit", "exponent=2000"),
    (["tf", "(" * 250 + "s" + ")" * 250], "nesting", "--limit", "nesting=300"),
    (["tf", "+".join(f"a{i}" for i in range(70)) + "+s"], "parameters", "--limit", "parameters=100"),
    (["tf", "(7^1000)^500*s"], "number_bits", "--limit", "number_bits=2000000"),
]
for args, name, *raise_it in cases:
    code, out, err = run(*args)
    check(code == 3, f"{name}: exit {code}, expected 3 ({err.strip()[:100]})")
    check(f"(raise it with --limit {name}=N)" in err, f"{name}: the message lacks the hint: {err.strip()[:160]}")
    extra = ["--limit", "degree=5000"] if name == "exponent" else []
    code, out, err = run(*args, *raise_it, *extra)
    check(code == 0, f"{name}: with {raise_it} exit {code} ({err.strip()[:160]})")

# the exact degree is refused before expansion; the limit holds for ilaplace's factors too
code, out, err = run("ilaplace", "1/((s+1)^150*(s+2)^100)")
check(code == 3 and "degree 250" in err, f"ilaplace degree: {code} {err.strip()}")

# batch: the limit of one line does not leak into the next (same worker process)
lines = "\n".join(json.dumps(x) for x in [
    {"command": "tf", "args": ["(s+1)^250", "--limit", "degree=300"]},
    {"command": "tf", "args": ["(s+1)^250"]},
]) + "\n"
code, out, err = run("batch", "-", stdin=lines)
res = [json.loads(l) for l in out.splitlines() if l.strip()]
check(len(res) == 2 and res[0]["status"] == 0 and res[1]["status"] == 3,
      f"batch --limit leaks: {[r.get('status') for r in res]}")

code, out, err = run("tf", "s", "--limit", "colour=3")
check(code == 2 and err.startswith("error: --limit: unknown limit 'colour'"), f"unknown limit: {err}")
finish()
