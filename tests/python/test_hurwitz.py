"""sdomain.hurwitz on numpy arrays (issue 18 item 4): exact stability of many rows, counts,
dtypes, the string path (the CLI command), agreement with numpy.roots, errors.
Run with PYTHONPATH=build/python (CTest sets it)."""
import sys
from fractions import Fraction

import numpy as np

import sdomain

from checks import check, failures  # noqa: E402 - tests/python/checks.py


def raises(cls, f, *args, **kw):
    try:
        f(*args, **kw)
    except cls as e:
        return str(e)
    except Exception as e:  # noqa: BLE001 - the wrong class is a failure too
        return f"wrong exception {type(e).__name__}: {e}"
    return None


# one polynomial: a bool, or Counts
check(sdomain.hurwitz([1, 3, 3, 1]) is True, "(s+1)^3 is stable")
check(sdomain.hurwitz([1, 1, 2, 8]) is False, "s^3+s^2+2s+8 is not (2 roots in Re s > 0)")
c = sdomain.hurwitz([1, 2, 1, 2], counts=True)  # (s+2)(s^2+1)
check(c == sdomain.Counts(False, 0, 2, 1, 0), f"(s+2)(s^2+1) counts {c}")
check((c.rhp, c.jw, c.lhp) == (0, 2, 1), "Counts fields")
c = sdomain.hurwitz(np.array([1, 1, 2, 2, 3]), counts=True)  # a zero in the first column
check((c.rhp, c.jw, c.lhp, c.stable) == (2, 0, 2, False), f"s^4+s^3+2s^2+2s+3 {c}")
check(sdomain.hurwitz([1, 3, 2, 0], counts=True) == (False, 0, 1, 2, 1), "a root at the origin")
check(sdomain.hurwitz([0, 0, 1, 3, 2]) is True, "leading zeros are a lower degree")
check(sdomain.hurwitz([7]) is True, "a non-zero constant has no roots: stable")

# 2-D: a boolean array; counts: arrays
A = np.array([[1, 3, 3, 1], [1, 1, 2, 8], [1, 2, 1, 2], [0, 1, 3, 2]])
s = sdomain.hurwitz(A)
check(isinstance(s, np.ndarray) and s.dtype == bool and s.tolist() == [True, False, False, True],
      f"2-D bool array {s}")
c = sdomain.hurwitz(A, counts=True)
check(c.rhp.tolist() == [0, 2, 0, 0] and c.jw.tolist() == [0, 0, 2, 0]
      and c.lhp.tolist() == [3, 1, 1, 2] and c.origin.tolist() == [0, 0, 0, 0], "2-D counts")
check(c.stable.tolist() == s.tolist() and len(c) == 4, "counts.stable")
check(c[2] == sdomain.Counts(False, 0, 2, 1, 0) and list(c)[0].lhp == 3, "HurwitzCounts rows")
check(c.certified.dtype == bool and not c.certified[2] and c.certified[0],
      f"certified flags {c.certified}")
check("4 rows" in repr(c), "repr")

# dtypes: int32, uint8, bool, float32, float64, object (Fractions, ints beyond int64)
want = s.tolist()
for dt in (np.int32, np.int16, np.uint8, np.float32, np.float64, np.int64):
    check(sdomain.hurwitz(A.astype(dt)).tolist() == want, f"dtype {dt.__name__}")
check(sdomain.hurwitz(np.asfortranarray(A.astype(float))).tolist() == want, "Fortran order")
check(sdomain.hurwitz(A[:, ::-1][:, ::-1]).tolist() == want, "a strided view")
check(sdomain.hurwitz(np.array([True, True])) is True, "bool dtype: s + 1")
check(sdomain.hurwitz([[1, 3, 3, 1], [1, 1, 2, 8]]).tolist() == [True, False], "list of lists")
F = np.array([[Fraction(1, 3), Fraction(1), 1], [1, 2**70, 2**70]], dtype=object)
c = sdomain.hurwitz(F, counts=True)
check(c.stable.tolist() == [True, True] and c.lhp.tolist() == [2, 2], f"object dtype {c.stable}")
check(sdomain.hurwitz([1, -(2**80), 1], counts=True).rhp == 2, "an int beyond int64 (list)")
check(sdomain.hurwitz(np.array([[1, 2**64 - 1, 1]], dtype=np.uint64)).tolist() == [True],
      "uint64 beyond int64")
# floats are their exact binary values: 0.1 is not 1/10, the answer is for the double
check(sdomain.hurwitz([1.0, 0.1, 0.01 / 4]) is True, "float coefficients")
x = np.array([1.0, 1.0, 1.0, 1.0 + 2.0**-52])  # Routh entry -2^-52: exact counter, 2 in RHP
check(sdomain.hurwitz(x, counts=True).rhp == 2, "a first-column entry of -2^-52")

# the string path: the CLI's hurwitz command, a Result
r = sdomain.hurwitz("1 3 3 1")
check(isinstance(r, sdomain.Result) and r.stable is True and r.roots["lhp"] == 3, "string path")
check(raises(sdomain.ParseError, sdomain.hurwitz, "1 x 3") is not None, "string path errors")

# agreement with numpy.roots on well-conditioned random rows (fixed seed): roots of
# random stable-ish rows are far from the axis, so their real parts decide
rng = np.random.default_rng(18)
agree = tested = 0
for n in range(1, 9):
    # roots with real parts bounded away from 0: products of (s - r)
    R = rng.uniform(0.2, 2.0, size=(60, n)) * rng.choice([-1, 1], size=(60, n))
    rows = np.array([np.poly(r) for r in R])
    got = sdomain.hurwitz(rows, counts=True)
    for i, row in enumerate(rows):
        re = np.roots(row).real
        tested += 1
        agree += got.rhp[i] == (re > 0).sum() and got.lhp[i] == (re < 0).sum() and got.jw[i] == 0
check(agree == tested, f"agreement with numpy.roots: {agree}/{tested}")
# complex pairs too: (s^2 + 2 a s + a^2 + b^2) factors
pairs = agree = 0
for _ in range(200):
    k = rng.integers(1, 5)
    p, want_rhp = np.array([1.0]), 0
    for _ in range(k):
        a = rng.uniform(0.2, 2.0) * rng.choice([-1, 1])
        b = rng.uniform(0.1, 3.0)
        p = np.polymul(p, [1.0, -2 * a, a * a + b * b])
        want_rhp += 2 * (a > 0)
    c = sdomain.hurwitz(p, counts=True)
    pairs += 1
    agree += c.rhp == want_rhp and c.lhp == 2 * k - want_rhp and c.jw == 0
check(agree == pairs, f"complex pairs {agree}/{pairs}")

# the batch equals the row-by-row answers (certified or not), 2-D vs 1-D
M = rng.integers(-5, 6, size=(300, 7))
M[:, 0] = rng.integers(1, 6, size=300)
c = sdomain.hurwitz(M, counts=True)
one = [sdomain.hurwitz(row.astype(object), counts=True) for row in M[:40]]  # the exact path
check(all(one[i] == c[i] for i in range(40)), "filter + fallback equal the exact path")
check(c.certified.sum() > 150, f"most random rows certified in floating point: {c.certified.sum()}")

# threads: the filter runs without the engine lock or the GIL, the fallbacks under the lock
from concurrent.futures import ThreadPoolExecutor

batches = [rng.integers(-3, 4, size=(2000, 6)) for _ in range(8)]
for b in batches:
    b[:, 0] = 1
serial = [sdomain.hurwitz(b, counts=True) for b in batches]
with ThreadPoolExecutor(4) as pool:
    threaded = list(pool.map(lambda b: sdomain.hurwitz(b, counts=True), batches * 2))
check(all((t.rhp == serial[i % 8].rhp).all() and (t.jw == serial[i % 8].jw).all()
          for i, t in enumerate(threaded)), "4 threads give the serial answers")
check(sum(int((~s.certified).sum()) for s in serial) > 100, "the threads used the exact counter")

# errors
e = raises(ValueError, sdomain.hurwitz, np.array([[1.0, 2.0], [np.nan, 1.0]]))
check(e is not None and "row 1" in e, f"NaN names the row: {e}")
e = raises(ValueError, sdomain.hurwitz, np.array([[1.0, 2.0], [1.0, 2.0], [np.inf, 1.0]]))
check(e is not None and "row 2" in e, f"inf names the row: {e}")
e = raises(ValueError, sdomain.hurwitz, np.array([[1, 2], [0, 0]]))
check(e is not None and "row 1" in e and "zero polynomial" in e, f"zero row: {e}")
e = raises(ValueError, sdomain.hurwitz, [Fraction(1), float("nan")])
check(e is not None and "row 0" in e, f"NaN in an object row: {e}")
check(raises(ValueError, sdomain.hurwitz, [[1, 2, 3], [1, 2]]) is not None, "ragged rows")
check(raises(TypeError, sdomain.hurwitz, np.array([1 + 2j, 1])) is not None, "complex")
check(raises(TypeError, sdomain.hurwitz, np.array(["1", "2"], dtype=object)) is not None,
      "strings in an object array")
check(raises(ValueError, sdomain.hurwitz, np.zeros((2, 0))) is not None, "no coefficients")
check(raises(ValueError, sdomain.hurwitz, np.ones((2, 2, 2))) is not None, "3-D")
check(raises(sdomain.Unsupported, sdomain.hurwitz, np.ones((1, 102))) is not None, "degree 101")
check(raises(TypeError, sdomain.hurwitz, [1, 2], assume=["K>0"]) is not None, "options")

# an empty batch
check(sdomain.hurwitz(np.zeros((0, 4))).shape == (0,), "no rows")

# regression (review of issue 18): a leading coefficient of -2^63 overflowed |a0| in the
# integer Routh pass; -2^63 s^2 + s + 1 has one root of each sign
c = sdomain.hurwitz(np.array([[np.iinfo(np.int64).min, 1, 1]]), counts=True)[0]
check((c.rhp, c.jw, c.lhp) == (1, 0, 1), f"int64 minimum as the leading coefficient: {c}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("ok")
