"""Tiny helpers for the CLI tests: run the built binary, parse JSON, report failures."""
import json
import subprocess
import sys

BIN = sys.argv[1] if len(sys.argv) > 1 else "build/sdomain"
failures = []


def run(*args, stdin=None):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, input=stdin, timeout=60)
    return p.returncode, p.stdout, p.stderr


def run_json(*args):
    code, out, err = run(*args, "--format", "json")
    if code != 0:
        raise AssertionError(f"{args}: exit {code}: {err.strip()}")
    return json.loads(out)


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


def finish():
    if failures:
        print(f"{len(failures)} failed")
        sys.exit(1)
    print("all passed")
