"""Thread safety (issue 18 item 5): GiNaC is not thread-safe, so the module serialises every
engine call behind one process-wide lock (engine/python/binding.h). Four threads making 50
mixed calls each must get exactly the answers of the same calls made one after another, and
a ThreadPoolExecutor map over 200 systems must complete with the serial answers."""
import concurrent.futures
import sys
import threading

import numpy as np

import sdomain

from checks import check, failures  # noqa: E402 - tests/python/checks.py


# mixed calls: each returns something printable that depends on the whole computation
CALLS = [
    lambda: sdomain.run("tf", "(s+3)/((s+1)*(s+2))"),
    lambda: sdomain.run("routh", "s^4+2*s^3+(K+3)*s^2+2*s+K", format="text"),
    lambda: sdomain.run("ilaplace", "(s+3)/(s*(s^2+2*s+5))"),
    lambda: sdomain.run("stability", "K/(s*(s+1)*(s+2))"),
    lambda: sdomain.run("roots", "s^5+2*s^4+24*s^3+48*s^2-25*s-50"),
    lambda: sdomain.run("specs", "4/(s^2+2*s+4)"),
    lambda: sdomain.run("locus", "K*(s+2)/(s*(s+1)*(s+3))"),
    lambda: sdomain.run("parfrac", "(s^2+2*s+3)/((s+1)^3)", format="latex"),
    lambda: sdomain.run("margins", "K/(s*(s+1)*(s+2))"),
    lambda: sdomain.run("sserror", "10/(s*(s+2))"),
    # the objects: arithmetic, feedback and roots of transfer functions, the in-process
    # transform, numpy samples, locus branches and the vectorised Hurwitz test
    lambda: repr((sdomain.tf("K/(s*(s+1))") * sdomain.tf("(s+2)/(s+3)")).feedback().subs(K=2).poles()),
    lambda: str(sdomain.ilaplace("(s+3)/(s*(s^2+2*s+5))").result),
    lambda: repr(sdomain.response("4/(s^2+2*s+4)").samples(np.linspace(0, 5, 11))[0].round(12).tolist()),
    lambda: repr(np.round(sdomain.locus("K/(s*(s+2))", samples=20).points, 9).tolist()),
    lambda: repr(sdomain.hurwitz(np.array([[1, 3, 3, 1], [1, 1, 2, 8], [1, 2, 1, 2]]), counts=True).rhp.tolist()),
    lambda: sdomain.Expr("sqrt(8) + K").latex(),
]


def answer(k):
    """Call k of a thread's sequence: an exception is an answer too (its class and text)."""
    try:
        return CALLS[k % len(CALLS)]()
    except sdomain.Error as e:
        return f"{type(e).__name__}: {e}"


def sequence(offset):
    return [(offset + k, answer(offset + k)) for k in range(50)]


serial = {}
for t in range(4):
    serial.update(dict(sequence(7 * t)))

results, errors = {}, []


def worker(t):
    try:
        results[t] = sequence(7 * t)
    except BaseException as e:  # noqa: BLE001 - a crash is what this test looks for
        errors.append(repr(e))


threads = [threading.Thread(target=worker, args=(t,)) for t in range(4)]
for th in threads:
    th.start()
for th in threads:
    th.join(timeout=600)
check(not any(th.is_alive() for th in threads), "the four threads finished")
check(not errors, f"no thread raised: {errors}")
for t in range(4):
    got = results.get(t, [])
    check(len(got) == 50, f"thread {t}: 50 answers, got {len(got)}")
    bad = [k for k, text in got if text != serial[k]]
    check(not bad, f"thread {t}: answers equal to the serial run (differ at calls {bad[:5]})")

# a pool over 200 systems: K/((s+a)(s+b)(s+c)) for 200 triples, the stability range of each
systems = [f"K/((s+{1 + i % 7})*(s+{2 + i % 5})*(s+{3 + i % 3}))" for i in range(200)]


def stable_range(g):
    return sdomain.run("stability", g, format="text")


want = [stable_range(g) for g in systems]
with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
    got = list(pool.map(stable_range, systems, timeout=600))
check(got == want, "ThreadPoolExecutor over 200 systems: the serial answers")
check("K < 60" in want[0], f"the first system's range is 0 < K < 60: {want[0][:200]!r}")

print("all passed" if not failures else f"{len(failures)} failed")
sys.exit(1 if failures else 0)
