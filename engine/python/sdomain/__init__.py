"""sdomain: exact s-domain analysis for classical control, from Python.

    >>> import sdomain
    >>> G = sdomain.tf("K/(s*(s+1))")
    >>> G.feedback().subs(K=2).poles()
    [Root('-1/2 + I*sqrt(7)/2'), Root('-1/2 - I*sqrt(7)/2')]

Transfer functions are objects (``sdomain.tf``, arithmetic, ``feedback``, ``series``,
``parallel``); exact values are ``sdomain.Expr`` (text, ``float()``, ``.evalf(K=2)``,
``.sympy()``, ``.latex()``); sampled data are numpy arrays (``sdomain.response(G).samples(t)``,
``sdomain.locus(G).branches``, ``sdomain.freq(G).evaluate(omega)``, ``sdomain.hurwitz(A)``).

Every other command of the CLI is a function too: positional arguments are the command's
arguments, keywords are its options (``assume=["K>0"]``, ``steps=True``, ``H="1/s"``,
``ic=["x(0)=1"]``). Results have the JSON fields as attributes, render themselves in
Jupyter (Markdown with math, SVG/PNG for plots), and convert to SymPy with ``.sympy()``.
Bad input raises ``ParseError`` (with ``.column``), unsupported input ``Unsupported``.
Calls from several threads are serialised inside the module (GiNaC is not thread-safe).
"""
from ._core import *  # noqa: F401,F403 - errors, run, Result, Plot, the command functions
from ._core import __all__ as _core_all
from ._expr import *  # noqa: F401,F403
from ._expr import __all__ as _expr_all
from ._tf import *  # noqa: F401,F403
from ._tf import __all__ as _tf_all
from ._sampling import *  # noqa: F401,F403
from ._sampling import __all__ as _sampling_all
from ._hurwitz import *  # noqa: F401,F403
from ._hurwitz import __all__ as _hurwitz_all
from ._laplace import *  # noqa: F401,F403

__all__ = sorted(set(_core_all) | set(_expr_all) | set(_tf_all) | set(_sampling_all) | set(_hurwitz_all))
