"""sdomain: exact s-domain analysis for classical control, from Python.

    >>> import sdomain
    >>> r = sdomain.routh("s^3+2*s^2+s+2")
    >>> r.rhp_count
    0

Every command of the CLI is a function: positional arguments are the command's
arguments, keywords are its options (``assume=["K>0"]``, ``steps=True``, ``H="1/s"``,
``ic=["x(0)=1"]``). Results have the JSON fields as attributes, render themselves in
Jupyter (Markdown with math, SVG for plots), and convert to SymPy with ``.sympy()``.
Bad input raises ``ParseError`` (with ``.column``), unsupported input ``Unsupported``.
"""
from ._core import *  # noqa: F401,F403 - errors, run, Result, Plot, the command functions
from ._core import __all__  # noqa: F401
from ._hurwitz import *  # noqa: F401,F403 - sdomain.hurwitz on numpy arrays (issue 18 item 4)
