"""Independent numeric checks for the stability tests: roots by mpmath, the Hurwitz verdict
from them, and sampled rational parameter values (seed the random module in the test)."""
import random

import mpmath


def roots(coeffs):
    """Numeric roots of a polynomial, highest power first (leading zeros dropped)."""
    while coeffs and coeffs[0] == 0:
        coeffs = coeffs[1:]
    if len(coeffs) <= 1:
        return []
    return mpmath.polyroots(coeffs, maxsteps=400, extraprec=80)


def hurwitz(coeffs):
    return all(mpmath.re(r) < -1e-9 for r in roots(coeffs))


def sample(lo=-5, hi=5):
    return mpmath.mpf(random.randint(lo * 100, hi * 100)) / 100
