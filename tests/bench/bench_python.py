"""The Python API's benchmark (issue 18), run by hand, never by CTest:
    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_python.py [path/to/sdomain]
Prints, in one run: 10^6 samples of an eighth-order step response into numpy, the vectorised
Hurwitz test of 10^6 random degree-8 rows beside numpy's vectorised Routh array on the same
rows, sdomain.ilaplace of the degree-16 function of bench_laplace in-process, and the CLI's
CSV of 10^6 samples. Times are the best of several runs (the median beside it): the machine's
other load shows in the median, not in the best."""
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import sdomain

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("SDOMAIN_BIN", os.path.join(HERE, "..", "..", "build", "sdomain"))


def timed(f, reps):
    """(best, median) seconds of `reps` calls of f."""
    runs = []
    for _ in range(reps):
        t0 = time.perf_counter()
        f()
        runs.append(time.perf_counter() - t0)
    return min(runs), statistics.median(runs)


def line(what, best, median, target):
    print(f"{what:<64} {best * 1e3:9.3f} ms  (median {median * 1e3:8.3f}; target {target})")


# --- 10^6 samples of an eighth-order step response ------------------------------------------
G8 = "1/((s+1)*(s+2)*(s+3)*(s+4)*(s^2+s+1)*(s^2+2*s+5))"
t = np.linspace(0.0, 16.0, 10**6)
t0 = time.perf_counter()
r = sdomain.response(G8)
r.samples(t)
first = time.perf_counter() - t0
best, median = timed(lambda: r.samples(t), 20)
line("response(G8).samples(t), 10^6 samples into numpy", best, median, "<= 10 ms")
print(f"{'   (the first call: analysis, compile and sampling)':<64} {first * 1e3:9.3f} ms")


# --- vectorised Hurwitz vs numpy's vectorised Routh -------------------------------------------
def numpy_routh_stable(A):
    """The Routh array of every row at once (numpy column arithmetic, float64, no special
    cases): True where the first column is all of one sign and non-zero."""
    A = np.asarray(A, dtype=np.float64)
    rows, m = A.shape
    n = m - 1
    w = n // 2 + 1
    a = np.zeros((rows, w + 1))
    b = np.zeros((rows, w + 1))
    a[:, : (n // 2 + 1)] = A[:, 0::2]
    b[:, : ((n + 1) // 2)] = A[:, 1::2]
    lead = a[:, 0]
    ok = b[:, 0] * lead > 0
    with np.errstate(divide="ignore", invalid="ignore"):  # a zero pivot: not stable anyway
        for _ in range(2, n + 1):
            c = np.zeros_like(a)
            c[:, :-1] = a[:, 1:] - (a[:, :1] / b[:, :1]) * b[:, 1:]
            ok &= c[:, 0] * lead > 0
            a, b = b, c
    return ok


rng = np.random.default_rng(18)
for name, A in [("integers 1..9", rng.integers(1, 10, size=(10**6, 9))),
                ("floats in (0, 1)", rng.random((10**6, 9)))]:
    ts, tsm = timed(lambda: sdomain.hurwitz(A), 5)
    tn, tnm = timed(lambda: numpy_routh_stable(A), 3)
    c = sdomain.hurwitz(A, counts=True)
    agree = (numpy_routh_stable(A) == c.stable).mean()
    line(f"hurwitz(A), 10^6 degree-8 rows, {name}", ts, tsm, "<= 100 ms (0.1 us/row)")
    print(f"   {ts * 1e9 / 1e6:.0f} ns/row, {int((~c.certified).sum())} rows by the exact counter; "
          f"numpy Routh {tn * 1e3:.1f} ms ({tn * 1e9 / 1e6:.0f} ns/row): numpy/sdomain {tn / ts:.1f}x; "
          f"answers agree on {agree:.4%}")


# --- ilaplace of the degree-16 function of bench_laplace, in-process ---------------------------
def workload(degree):
    real = degree // 2 if degree <= 16 else 8
    pairs = (degree - real) // 2
    den = "*".join(f"(s+{k})" for k in range(1, real + 1)) + "".join(f"*(s^2+2*s+{1 + j * j})" for j in range(1, pairs + 1))
    num = "+".join(str(c + 1) + (f"*s^{c}" if c else "") for c in range(degree))
    return f"({num})/({den})"


F16 = workload(16)
sdomain.ilaplace(F16)
best, median = timed(lambda: sdomain.ilaplace(F16), 100)
line("sdomain.ilaplace(F), degree 16, in-process", best, median, "<= 1 ms")
best, median = timed(lambda: sdomain.run("ilaplace", F16), 20)
line("   the same through the command's JSON (sdomain.run)", best, median, "-")

# --- the CLI's CSV of 10^6 samples -------------------------------------------------------------
best, median = timed(lambda: subprocess.run([CLI, "response", G8, "--samples", "1000000", "--format", "csv"],
                                            stdout=subprocess.DEVNULL, check=True), 5)
line("sdomain response G8 --samples 1000000 --format csv (process)", best, median, "<= 150 ms")
