"""Transfer functions as objects (``sdomain.TransferFunction``), python-control style.

    >>> import sdomain
    >>> G = sdomain.tf("K/(s*(s+1))")
    >>> G.feedback()
    TransferFunction('K/(s^2 + s + K)')
    >>> sdomain.tf(num=[1, 3], den=[1, 3, 2]).poles()
    [Root('-1'), Root('-2')]

A TransferFunction holds the canonical text of the normalised G(s) (numerator and
denominator with common factors cancelled; a numeric denominator made monic, a symbolic
one with its leading coefficient's sign made positive where the assumptions decide it),
plus the assumptions it was made with. ``str(G)`` is that text, a valid argument of every
command (``sdomain.stability(str(G), assume=G.assume)``).
"""
import json as _json

from . import _sdomain
from ._core import Error, Result, _expressions, run
from ._expr import Expr, Root, _convert, _engine, _sympy_text, _value_text

__all__ = ["TransferFunction", "tf", "from_sympy", "feedback", "series", "parallel"]


class RootList(list):
    """A list of Root (repeated by multiplicity, as the CLI's JSON lists them).
    ``.unsolved`` lists ``(factor, multiplicity)`` for factors with parameters and no closed
    form (their roots are not in the list); ``.complete`` is True when there are none;
    ``.exact`` is False when some root is a numeric approximation."""

    def __init__(self, roots, unsolved=()):
        super().__init__(roots)
        self.unsolved = [(Expr(f), m) for f, m in unsolved]
        self.complete = not self.unsolved
        self.exact = all(r.exact for r in roots)

    def values(self):
        """The complex values as a numpy array (TypeError when a root has parameters)."""
        import numpy

        return numpy.array([complex(r) for r in self], dtype=complex)


def _operand(x):
    """(text, assumptions, hidden modes) of an operand: a TransferFunction, a string, a
    number (exact: floats from their decimal repr) or a SymPy expression."""
    if isinstance(x, TransferFunction):
        return "(" + x._text + ")", x._assume, x._hidden
    return _value_text(x), (), []


def _merge(assumes):
    out = []
    for a in assumes:
        for c in a:
            if c not in out:
                out.append(c)
    return tuple(out)


def _combine(template, *operands):
    """The normalised combination: `template` formatted with the operands' texts, built and
    normalised by the engine in one call; assumptions and hidden modes carried along."""
    parts = [_operand(x) for x in operands]
    text = template.format(*[p[0] for p in parts])
    hidden = [m for p in parts for m in p[2]]
    return TransferFunction._make(text, _merge(p[1] for p in parts), hidden=hidden)


class TransferFunction:
    """A transfer function G(s), exact (see ``sdomain.tf`` for the ways to make one).

    Arithmetic ``G*H``, ``G+H``, ``G-H``, ``G/H``, ``-G``, ``G**n`` (n an integer, negative
    too) with TransferFunctions, numbers and strings on either side (``2*G``, ``"1/s"*G``);
    ``G.feedback(H)``; the results are normalised as the CLI's ``tf`` does (common factors
    cancelled: what cancels is a hidden mode, listed in ``G.hidden_modes``).

    ``G == H`` is exact equality of the normalised functions (G - H normalises to 0).
    """

    __slots__ = ("_text", "_assume", "_info", "_hidden", "_roots", "_latex", "_coeffs", "_source", "_result")

    @classmethod
    def _make(cls, text, assume=(), subs=None, ode=False, hidden=(), source=False):
        info = _engine(_sdomain.tf_make, text, list(assume), dict(subs or {}), bool(ode))
        g = cls.__new__(cls)
        g._text = info["text"]
        g._assume = tuple(assume)
        g._info = info
        g._hidden = list(hidden) + list(info["hidden_modes"])
        g._roots = g._latex = g._coeffs = g._result = None
        # what the tf command analyses: the text as the user gave it (its notes, hidden
        # modes), the ODE (tf --ode keeps its polynomials whole), else the canonical text
        g._source = ((), {"ode": text}) if ode else ((text,), {}) if source else ((g._text,), {})
        return g

    _STATE = ("_text", "_assume", "_info", "_hidden", "_source")

    def __getstate__(self):
        # the value only (copy, pickle); the caches are filled again when asked
        return {k: getattr(self, k) for k in self._STATE}

    def __setstate__(self, state):
        for k in self._STATE:
            setattr(self, k, state[k])
        self._roots = self._latex = self._coeffs = self._result = None

    def __init__(self, G, assume=None):
        """``TransferFunction(text_or_G, assume=None)``: the same as ``sdomain.tf``."""
        h = tf(G, assume=assume)
        for k in self.__slots__:
            setattr(self, k, getattr(h, k))

    # --- the value -------------------------------------------------------------------
    @property
    def text(self):
        """The canonical text of G(s) (``str(G)``)."""
        return self._text

    @property
    def assume(self):
        """The assumptions G was made with (a list of conditions, e.g. ``["K>0"]``): pass
        them on with ``assume=G.assume``."""
        return list(self._assume)

    def __str__(self):
        return self._text

    def __repr__(self):
        if self._assume:
            return f"TransferFunction({self._text!r}, assume={list(self._assume)!r})"
        return f"TransferFunction({self._text!r})"

    def latex(self):
        """``G(s) = \\frac{N}{D}`` in LaTeX (computed when asked, then cached)."""
        if self._latex is None:
            self._latex = "G(s) = " + _engine(_sdomain.tf_latex, self._text)
        return self._latex

    def _repr_latex_(self):
        return "$" + self.latex() + "$"

    def sympy(self):
        """G(s) as a SymPy expression (s a complex Symbol, parameters real Symbols)."""
        return _convert(self._text)

    def __hash__(self):
        return hash(self._text)

    def __eq__(self, other):
        if isinstance(other, TransferFunction):
            o = other._text
        else:
            try:
                o = _value_text(other)
            except TypeError:
                return NotImplemented
        if self._text == o:
            return True
        try:
            return bool(_engine(_sdomain.tf_equal, self._text, o))
        except Error:  # the other side is no transfer function ("t + 1", "x = 2")
            return False

    def __ne__(self, other):
        r = self.__eq__(other)
        return r if r is NotImplemented else not r

    # --- structure -------------------------------------------------------------------
    def _coefficients(self):
        if self._coeffs is None:
            num, den = self._info["num"], self._info["den"]
            infos = _engine(_sdomain.expr_infos, num + den)
            exprs = [Expr._from_info(i) for i in infos]
            self._coeffs = (exprs[:len(num)], exprs[len(num):])
        return self._coeffs

    @property
    def num(self):
        """Numerator coefficients, highest power first, as a list of Expr (``[Expr('1'),
        Expr('3')]`` for s + 3); ``[Expr('0')]`` for G = 0."""
        return list(self._coefficients()[0])

    @property
    def den(self):
        """Denominator coefficients, highest power first, as a list of Expr (monic when
        numeric: the engine divides by a numeric leading coefficient)."""
        return list(self._coefficients()[1])

    @staticmethod
    def _array(coeffs, what):
        import numpy

        values = []
        for c in coeffs:
            if c.free_symbols:
                raise TypeError(f"the {what} has symbols ({', '.join(c.free_symbols)}): use .subs() first")
            values.append(complex(c))
        if all(v.imag == 0 for v in values):
            return numpy.array([v.real for v in values], dtype=float)
        return numpy.array(values, dtype=complex)

    @property
    def num_array(self):
        """The numerator coefficients as a numpy float array (complex if any is not real);
        TypeError when a coefficient has symbols."""
        return self._array(self._coefficients()[0], "numerator")

    @property
    def den_array(self):
        """The denominator coefficients as a numpy float array (see num_array)."""
        return self._array(self._coefficients()[1], "denominator")

    @property
    def order(self):
        """The degree of the denominator."""
        return self._info["order"]

    @property
    def type(self):
        """The system type: the number of poles at s = 0."""
        return self._info["type"]

    @property
    def relative_degree(self):
        """deg D - deg N (0 for G = 0)."""
        return self._info["relative_degree"]

    @property
    def is_proper(self):
        """deg N <= deg D."""
        return self._info["relative_degree"] >= 0

    @property
    def is_strictly_proper(self):
        """deg N < deg D (or G = 0)."""
        return self._info["relative_degree"] > 0 or self._info["zero"]

    @property
    def free_symbols(self):
        """The parameters of G (names, sorted as the engine orders them: K1 < K2 < K10)."""
        return tuple(self._info["symbols"])

    @property
    def delay(self):
        """T of a dead time exp(-T*s) as an Expr, or None."""
        return Expr(self._info["delay"]) if self._info["delay"] else None

    @property
    def hidden_modes(self):
        """The factors that cancelled while G was built (products, quotients, feedback,
        parallel, an ODE's common factor), each a dict: factor, multiplicity, where (the
        operation), roots (texts), stable (True/False, None when parameters decide it),
        note. Such a mode stays in every loop built from the parts. Modes cancelled inside
        one string given to ``tf`` are listed too; the canonical text itself no longer
        shows them."""
        return [dict(m) for m in self._hidden]

    # --- analysis --------------------------------------------------------------------
    def _roots_data(self):
        if self._roots is None:
            self._roots = _engine(_sdomain.tf_roots, self._text, list(self._assume))
        return self._roots

    @staticmethod
    def _root_list(rows, unsolved):
        roots = []
        for r in rows:
            value = r["approx"]
            root = Root(r["value"], exact=r["exact"], multiplicity=r["multiplicity"], value=value,
                        symbols=r["symbols"])
            roots += [root] * r["multiplicity"]
        return RootList(roots, unsolved)

    def poles(self):
        """The poles: a list of Root, repeated by multiplicity (each Root also carries
        ``.multiplicity``, ``.exact`` and the complex ``.value``).

            >>> tf("1/(s+1)^2").poles()
            [Root('-1', multiplicity=2), Root('-1', multiplicity=2)]"""
        d = self._roots_data()
        return self._root_list(d["poles"], d["poles_unsolved"])

    def zeros(self):
        """The zeros: a list of Root, repeated by multiplicity (as poles())."""
        d = self._roots_data()
        return self._root_list(d["zeros"], d["zeros_unsolved"])

    def dcgain(self):
        """G(0) as an Expr; ``Expr('oo')`` (float: inf) for a pole at s = 0."""
        return Expr(self._roots_data()["dc_gain"])

    def analysis(self, **options):
        """The full ``tf`` command on G: a Result with the CLI's JSON fields (numerator,
        poles, notes, hidden_modes, ...; ``.markdown()``, ``.text()``). Keywords are the
        command's options (``steps=True``, ``verify=True``). G made from a string or an ODE
        is analysed as given (``tf --ode EQ`` keeps the ODE's polynomials: its
        ``common_factor``); otherwise its canonical text is."""
        args, source_options = self._source
        options = dict(source_options, **options)
        if self._assume:
            options["assume"] = list(self._assume)
        data = _expressions(_json.loads(run("tf", *args, format="json", **options)))
        return Result("tf", args, options, data)

    def __getattr__(self, name):
        # The analysis's fields as attributes (G.numerator, G.transfer_function,
        # G.common_factor): the tf command runs once, on first use.
        if name.startswith("_"):
            raise AttributeError(name)
        if self._result is None:
            self._result = self.analysis()
        if name in self._result:
            return self._result[name]
        raise AttributeError(f"TransferFunction has no attribute {name!r} (nor has its tf analysis: "
                             f"{', '.join(self._result.keys())})")

    def __call__(self, s):
        """G(s) at a complex number (or each element of an array: a numpy array); the
        parameters need values first (``G.subs(K=2)(1j)``)."""
        if hasattr(s, "__len__") or hasattr(s, "shape"):
            import numpy

            a = numpy.asarray(s, dtype=complex)
            out = numpy.array([self(complex(x)) for x in a.ravel()], dtype=complex)
            return out.reshape(a.shape)
        return self.evalf(s=s)

    def evalf(self, s=None, **values):
        """``G.evalf(s=1j, K=2)``: the complex value of G at s; without s, the exact G with the
        values substituted (``G.subs``)."""
        if s is None:
            return self.subs(values)
        if self.free_symbols and not all(n in values for n in self.free_symbols):
            missing = [n for n in self.free_symbols if n not in values]
            raise TypeError(f"G has free symbols {', '.join(missing)}: give them values (K=2)")
        subs = {k: _value_text(v) for k, v in values.items()}
        return _engine(_sdomain.tf_eval, self._text, complex(s), subs)

    def subs(self, values=None, **kw):
        """G with parameters replaced by exact values: ``G.subs(K=2)``, ``G.subs({"K": "1/2"})``
        (floats exactly from their decimal repr), normalised again."""
        values = dict(values or {}, **kw)
        return TransferFunction._make(self._text, self._assume,
                                      subs={k: _value_text(v) for k, v in values.items()},
                                      hidden=self._hidden)

    # --- arithmetic ------------------------------------------------------------------
    def __mul__(self, o):
        return _combine("{0}*{1}", self, o)

    def __rmul__(self, o):
        return _combine("{0}*{1}", o, self)

    def __truediv__(self, o):
        return _combine("{0}/{1}", self, o)

    def __rtruediv__(self, o):
        return _combine("{0}/{1}", o, self)

    def __add__(self, o):
        return _combine("{0}+{1}", self, o)

    def __radd__(self, o):
        return _combine("{0}+{1}", o, self)

    def __sub__(self, o):
        return _combine("{0}-{1}", self, o)

    def __rsub__(self, o):
        return _combine("{0}-{1}", o, self)

    def __neg__(self):
        return _combine("-{0}", self)

    def __pos__(self):
        return self

    def __pow__(self, n):
        if not isinstance(n, int) or isinstance(n, bool):
            try:
                import numbers

                if isinstance(n, numbers.Integral):
                    n = int(n)
                else:
                    raise TypeError
            except TypeError:
                raise TypeError(f"G ** n needs an integer n, not {n!r}") from None
        return _combine("{0}^(" + str(n) + ")", self)

    def feedback(self, H=1, sign=-1):
        """The closed loop G/(1 + G H) (sign -1, negative feedback: python-control's
        convention) or G/(1 - G H) (sign +1). H: a TransferFunction, string or number."""
        return feedback(self, H, sign)


def feedback(G, H=1, sign=-1):
    """``feedback(G, H=1, sign=-1)``: G/(1 + G H) for sign -1 (negative feedback), G/(1 - G H)
    for +1; a TransferFunction (G, H: TransferFunctions, strings or numbers).

        >>> feedback("10/(s*(s+2))")
        TransferFunction('10/(s^2 + 2*s + 10)')"""
    if sign not in (1, -1):
        raise ValueError("the feedback sign must be +1 (positive) or -1 (negative)")
    return _combine("feedback({0},{1}" + (",+1)" if sign == 1 else ")"), G, H)


def series(*systems):
    """``series(G1, G2, ...)``: the product G1 G2 ..., a TransferFunction."""
    if not systems:
        raise TypeError("series needs at least one system")
    return _combine("series(" + ",".join("{%d}" % i for i in range(len(systems))) + ")", *systems)


def parallel(*systems):
    """``parallel(G1, G2, ...)``: the sum G1 + G2 + ..., a TransferFunction."""
    if not systems:
        raise TypeError("parallel needs at least one system")
    return _combine("parallel(" + ",".join("{%d}" % i for i in range(len(systems))) + ")", *systems)


def _poly_text(coeffs, what):
    """The polynomial text of a coefficient list, highest power first."""
    if isinstance(coeffs, (str, int, float)) or not hasattr(coeffs, "__iter__"):
        coeffs = [coeffs]
    coeffs = list(coeffs)
    if not coeffs:
        raise ValueError(f"{what}: an empty coefficient list")
    n = len(coeffs) - 1
    terms = [f"{_value_text(c)}*s^{n - k}" for k, c in enumerate(coeffs)]
    return "(" + "+".join(terms) + ")"


def tf(G=None, *, num=None, den=None, ode=None, assume=None):
    """Make a TransferFunction.

    - ``tf("K/(s*(s+1))")``: from the engine's syntax (feedback(G,H), series, parallel,
      exp(-T*s) inside allowed); ``assume=["K>0"]`` records assumptions (they decide
      signs: the leading coefficient of a symbolic denominator is made positive);
    - ``tf(num=[1, 3], den=[1, 3, 2])``: python-control's coefficient lists, highest power
      first; coefficients may be ints, floats (read exactly from their decimal repr:
      0.5 is 1/2, 0.1 is 1/10), strings ("K", "1/2"), Fractions or SymPy numbers;
    - ``tf(ode="y'' + 3*y' + 2*y = u' + u")``: Y(s)/U(s) of the ODE (zero initial values;
      a factor common to both sides cancels and is listed in ``hidden_modes``);
    - ``tf(G)`` copies a TransferFunction (adding ``assume``); a SymPy expression goes
      through ``from_sympy``; a number is a constant gain.

    The result is normalised: common factors cancelled, a numeric denominator monic.
    Bad input raises ParseError (``.column`` in the text given), unsupported input
    Unsupported.

        >>> G = sdomain.tf("K/(s*(s+1))")
        >>> G.feedback().subs(K=2).poles()
        [Root('-1/2 + I*sqrt(7)/2'), Root('-1/2 - I*sqrt(7)/2')]
        >>> tf(num=[0.5], den=[1, 1])
        TransferFunction('(1/2)/(s + 1)')
    """
    assume = tuple(assume or ())
    if ode is not None:
        if G is not None or num is not None or den is not None:
            raise TypeError("tf takes either G, num/den, or ode=")
        return TransferFunction._make(ode, assume, ode=True)
    if num is not None or den is not None:
        if G is not None:
            raise TypeError("tf takes either G or num=/den=, not both")
        text = _poly_text(num if num is not None else [1], "num") + "/" + \
            _poly_text(den if den is not None else [1], "den")
        return TransferFunction._make(text, assume)
    if G is None:
        raise TypeError("tf needs G, num=/den= or ode=")
    if isinstance(G, TransferFunction):
        return TransferFunction._make(G._text, _merge([G._assume, assume]), hidden=G._hidden)
    if isinstance(G, str):
        return TransferFunction._make(G, assume, source=True)
    return TransferFunction._make(_value_text(G), assume)


def from_sympy(expr, assume=None):
    """A SymPy rational function of s (a Symbol named s; other symbols are parameters) as a
    TransferFunction, through SymPy's printer and the engine's parser.

        >>> import sympy; s, K = sympy.symbols("s K")
        >>> from_sympy(K/(s**2 + 3*s + 2))
        TransferFunction('K/(s^2 + 3*s + 2)')"""
    return TransferFunction._make(_sympy_text(expr), tuple(assume or ()))
