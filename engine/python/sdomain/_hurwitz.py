"""Vectorised exact stability: ``sdomain.hurwitz(A)`` for a numpy array of coefficient rows.

    >>> import numpy as np, sdomain
    >>> sdomain.hurwitz(np.array([[1, 3, 3, 1], [1, 1, 2, 8]]))
    array([ True, False])

Every answer is exact. Each row goes through the Routh array in floating point with a
certified bound on every error (a floating-point filter); a row the filter cannot decide
(a zero in the first column, roots on the imaginary axis, an entry too small to trust)
goes to the exact pass (integer Routh arrays for integer rows, then the exact counter:
gcd(p(s), p(-s)) and a Sturm chain).
Floats are taken as the exact binary values they hold (0.1 is 3602879701896397/2^55).
Leading zeros in a row are a lower degree: ``[0, 1, 3, 2]`` is ``s^2 + 3 s + 2``.
A string argument runs the CLI's ``hurwitz`` command and returns its Result.
"""
import numbers
from collections import namedtuple
from decimal import Decimal as _Decimal
from fractions import Fraction

import numpy as _np

from . import _core, _sdomain

__all__ = ["hurwitz", "Counts", "HurwitzCounts"]

_command = getattr(_core, "hurwitz", None)  # the CLI command: string input
_INT64_MAX = 2**63 - 1

Counts = namedtuple("Counts", ["stable", "rhp", "jw", "lhp", "origin"])
Counts.__doc__ = """Root counts of one polynomial (with multiplicity): ``stable`` (every root in
Re s < 0), ``rhp`` (Re s > 0), ``jw`` (on the imaginary axis, the origin included), ``lhp``
(Re s < 0) and ``origin`` (at s = 0). ``sdomain.hurwitz([1, 0, 1], counts=True)`` is
``Counts(stable=False, rhp=0, jw=2, lhp=0, origin=0)``."""


class HurwitzCounts:
    """Root counts of many polynomials, one entry per row, as numpy arrays: ``stable``
    (bool), ``rhp``, ``jw``, ``lhp``, ``origin`` (int32), and ``certified`` (bool: True
    where the floating-point filter decided, False where the exact pass did: integer
    Routh arrays, then the exact counter; the answers are exact either way).

        >>> c = sdomain.hurwitz(np.array([[1, 3, 3, 1], [1, 0, 1, 0]]), counts=True)
        >>> c.rhp, c.jw
        (array([0, 0], dtype=int32), array([0, 3], dtype=int32))
        >>> c[1]
        Counts(stable=False, rhp=0, jw=3, lhp=0, origin=1)
    """

    def __init__(self, stable, rhp, jw, lhp, origin, certified):
        self.stable, self.rhp, self.jw, self.lhp, self.origin = stable, rhp, jw, lhp, origin
        self.certified = certified

    def __len__(self):
        return len(self.stable)

    def __getitem__(self, i):
        """The Counts of row i."""
        return Counts(bool(self.stable[i]), int(self.rhp[i]), int(self.jw[i]), int(self.lhp[i]),
                      int(self.origin[i]))

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def __repr__(self):
        return (f"HurwitzCounts({len(self)} rows: {int(self.stable.sum())} stable, "
                f"{int((~self.certified).sum())} decided by the exact counter)")


def hurwitz(coeffs, counts=False, **options):
    """hurwitz(coeffs, counts=False): are all roots of each polynomial in Re s < 0 (exact).

    ``coeffs``: a 2-D array (one polynomial per row, highest power first; int, float or
    object dtype of ints/Fractions) or a 1-D array or list (one polynomial).

        >>> sdomain.hurwitz([1, 3, 3, 1])
        True
        >>> sdomain.hurwitz(np.array([[1, 3, 3, 1], [1, 1, 2, 8]]))
        array([ True, False])
        >>> sdomain.hurwitz([1, 2, 1, 2], counts=True)        # (s + 2)(s^2 + 1)
        Counts(stable=False, rhp=0, jw=2, lhp=1, origin=0)
        >>> sdomain.hurwitz("1 3 3 1").stable                 # a string: the CLI command
        True

    Returns a bool (1-D input) or a boolean numpy array (2-D); with ``counts=True`` a
    ``Counts`` (1-D) or a ``HurwitzCounts`` of arrays (2-D). A string runs the CLI's
    ``hurwitz`` command and returns its ``Result``. Raises ValueError naming the row for
    NaN/infinity or a row of zeros, TypeError for other element types, ``Unsupported``
    beyond degree 100.
    """
    if isinstance(coeffs, str):
        if _command is None:
            raise _core.Unsupported("this build has no hurwitz command")
        return _command(coeffs, **options)  # its Result has the counts either way
    if options:
        raise TypeError(f"hurwitz() with an array takes no options: {', '.join(options)}")
    a = _as_array(coeffs)
    single = a.ndim == 1
    if single:
        a = a[None, :]
    if a.ndim != 2:
        raise ValueError(f"expected one polynomial per row (a 1-D or 2-D array), got {a.ndim}-D")
    if a.shape[1] == 0:
        raise ValueError("a polynomial needs at least one coefficient")
    if a.shape[1] - 1 > _sdomain.hurwitz_max_degree:
        raise _core.Unsupported(f"degree {a.shape[1] - 1} over the limit of "
                                f"{_sdomain.hurwitz_max_degree} for hurwitz")
    stable, rhp, jw, lhp, origin, certified = _dispatch(a, counts)
    if single:
        if counts:
            return Counts(bool(stable[0]), int(rhp[0]), int(jw[0]), int(lhp[0]), int(origin[0]))
        return bool(stable[0])
    if counts:
        return HurwitzCounts(stable, rhp, jw, lhp, origin, certified)
    return stable


def _as_array(coeffs):
    if isinstance(coeffs, _np.ndarray):
        return coeffs
    try:
        return _np.asarray(coeffs)
    except ValueError:  # a ragged list of rows
        raise ValueError("rows of different lengths: give every row the same number of "
                         "coefficients (leading zeros for the lower degrees)") from None


def _dispatch(a, counts):
    kind = a.dtype.kind
    if kind in "biu":
        if kind == "u" and a.dtype.itemsize == 8 and a.size and int(a.max()) > _INT64_MAX:
            return _exact(a, counts)
        return _sdomain.hurwitz_int(_np.ascontiguousarray(a, dtype=_np.int64), counts)
    if kind == "f":
        if a.dtype.itemsize > 8:  # long double: more bits than a double holds
            return _exact(a, counts)
        return _sdomain.hurwitz_float(_np.ascontiguousarray(a, dtype=_np.float64), counts)
    if kind == "O":
        return _exact(a, counts)
    raise TypeError(f"hurwitz: coefficients of dtype {a.dtype} are not real numbers "
                    "(use int, float, or an object array of ints/Fractions)")


def _fraction(x, row):
    """The exact rational value of one coefficient."""
    if isinstance(x, (bool, _np.bool_)):
        return Fraction(int(x))
    if isinstance(x, numbers.Integral):
        return Fraction(int(x))
    if isinstance(x, numbers.Rational):
        return Fraction(int(x.numerator), int(x.denominator))
    if isinstance(x, (float, _np.floating, _Decimal)):
        finite = x.is_finite() if isinstance(x, _Decimal) else bool(_np.isfinite(x))
        if not finite:
            raise ValueError(f"row {row}: a coefficient is not finite (NaN or infinity)")
        n, d = x.as_integer_ratio()  # the exact value
        return Fraction(n, d)
    raise TypeError(f"hurwitz: row {row} has a coefficient of type {type(x).__name__} "
                    "(expected int, float or Fraction)")


def _exact(a, counts):
    """Row by row through the exact counter (object arrays, integers beyond int64)."""
    rows = []
    for i, row in enumerate(a):
        fr = [_fraction(x, i) for x in row]
        if all(f == 0 for f in fr):
            raise ValueError(f"row {i}: the zero polynomial has no root counts")
        rows.append([(str(f.numerator), str(f.denominator)) for f in fr])
    res = _sdomain.hurwitz_exact(rows)
    n = len(res)
    c = _np.array(res, dtype=_np.int32).reshape(n, 4)
    rhp, jw, lhp, origin = (c[:, k].copy() for k in range(4))
    stable = (rhp == 0) & (jw == 0)
    if not counts:
        rhp = jw = lhp = origin = None
    return stable, rhp, jw, lhp, origin, _np.zeros(n, dtype=bool)
