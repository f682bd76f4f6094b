"""Exact expressions (``sdomain.Expr``) and roots (``sdomain.Root``).

An ``Expr`` holds the engine's canonical text of an exact expression (the form the CLI's
JSON prints, which sdomain's parser and SymPy both read). It prints as that text,
converts with ``.sympy()``, evaluates with ``float()`` / ``complex()`` when it has no
symbols and with ``.evalf(K=2)`` when it has; ``.latex()`` is computed only when asked.

    >>> e = Expr("K/(s+1)")
    >>> e.free_symbols
    ('K', 's')
    >>> e.evalf(K=2, s=1)
    1.0
"""
import re as _re
from fractions import Fraction as _Fraction

from . import _sdomain
from ._core import Error, _raise

__all__ = ["Expr", "Root"]

_INFINITY = ("oo", "-oo")


def _inf(text):
    return float("inf") if text == "oo" else float("-inf")


def _engine(fn, *args):
    """Call an engine function, its errors raised as sdomain.ParseError / Unsupported."""
    try:
        return fn(*args)
    except _sdomain.EngineInputError as e:
        status, message = 2, str(e)
    except _sdomain.EngineUnsupported as e:
        status, message = 3, str(e)
    except _sdomain.EngineInternal as e:
        status, message = 1, "internal error: " + str(e)
    _raise(status, "error: " + message)  # outside the except: no chained C++ traceback


def _value_text(v):
    """A Python value as exact text for the engine's parser: ints as they are, floats from
    their shortest decimal repr (0.1 is read as 1/10 exactly), Fractions p/q, complex
    a+b*I, SymPy numbers and expressions through their printer, Expr/strings as given."""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if v != v or v in (float("inf"), float("-inf")):
            raise ValueError(f"{v!r} is not a finite number")
        return repr(v)
    if isinstance(v, _Fraction):
        return f"({v.numerator}/{v.denominator})"
    if isinstance(v, complex):
        return f"({_value_text(v.real)}+({_value_text(v.imag)})*I)"
    if isinstance(v, Expr):
        return "(" + v.text + ")"
    if isinstance(v, str):
        return "(" + v + ")" if v.strip() else v
    if hasattr(v, "free_symbols") and type(v).__module__.startswith("sympy"):
        return "(" + _sympy_text(v) + ")"
    try:  # numpy scalars and other numbers
        import numbers

        if isinstance(v, numbers.Integral):
            return str(int(v))
        if isinstance(v, numbers.Real):
            return _value_text(float(v))
        if isinstance(v, numbers.Complex):
            return _value_text(complex(v))
    except ImportError:  # pragma: no cover
        pass
    raise TypeError(f"cannot read {type(v).__name__} {v!r} as an exact value")


def _sympy_text(e):
    """SymPy's text of an expression in the engine's syntax (^ for powers, I, pi)."""
    import sympy

    text = sympy.sstr(e, order=None)
    return text.replace("**", "^")


def _convert(text):
    """The SymPy object of an engine text: parameters are real symbols, s is complex, t real
    (the convention of sdomain's Result.sympy())."""
    import sympy

    if text in _INFINITY:
        return sympy.oo if text == "oo" else -sympy.oo
    names = set(_re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))
    local = {n: sympy.Symbol(n, real=True) for n in names}
    local.update({"I": sympy.I, "pi": sympy.pi, "oo": sympy.oo, "exp": sympy.exp, "sin": sympy.sin,
                  "cos": sympy.cos, "sqrt": sympy.sqrt, "Heaviside": sympy.Heaviside,
                  "DiracDelta": sympy.DiracDelta, "sinh": sympy.sinh, "cosh": sympy.cosh,
                  "acos": sympy.acos, "atan": sympy.atan, "log": sympy.log, "tan": sympy.tan,
                  "asin": sympy.asin, "Abs": sympy.Abs, "abs": sympy.Abs, "tanh": sympy.tanh})
    local["s"] = sympy.Symbol("s")
    # abstract functions f(t), F(s) and their derivatives at a point (laplace's rules)
    local.update({"Derivative": sympy.Derivative, "Subs": sympy.Subs})
    for n in names:
        if len(n) == 1 and n not in ("s", "t", "I", "E") and _re.search(r"\b" + n + r"\s*\(", text):
            local[n] = sympy.Function(n)
    return sympy.sympify(text.replace("^", "**"), locals=local)


class Expr:
    """An exact expression, held as the engine's canonical text.

    ``Expr(value)`` reads a string (``"K/(s+1)"``), an int, a float (its decimal repr,
    exactly: ``0.1`` is 1/10), a Fraction or a SymPy expression, and normalises it to the
    canonical text. ``str(e)`` is that text, ``e.text`` too; ``e.sympy()`` the SymPy object;
    ``float(e)`` / ``complex(e)`` its value when it has no symbols (TypeError naming them
    otherwise); ``e.evalf(K=2)`` substitutes and evaluates; ``e.latex()`` is LaTeX;
    ``e == f`` is exact equality (the difference normalises to 0); hashing uses the text.

        >>> Expr("1/2 + 1/3")
        Expr('5/6')
        >>> float(Expr("sqrt(2)/2"))
        0.7071067811865476
    """

    __slots__ = ("_text", "_sym", "_val", "_latex")

    def __init__(self, value):
        if isinstance(value, Expr):
            self._set(value._text, value._symbols, value._value)
            return
        text = value.strip() if isinstance(value, str) else _value_text(value)
        if text in _INFINITY:
            self._set(text, (), complex(_inf(text), 0))
            return
        canonical, symbols, number = _engine(_sdomain.expr_info, text)
        self._set(canonical, tuple(symbols), number)

    def _set(self, text, symbols, value):
        self._text, self._sym, self._val = text, tuple(symbols), value
        self._latex = None

    @classmethod
    def _from_info(cls, info):
        e = cls.__new__(cls)
        e._set(*info)
        return e

    @classmethod
    def _canonical(cls, text, latex=None):
        """An Expr of text the engine printed (already canonical), with its LaTeX twin when
        the engine gave one: no engine call until its symbols or value are asked for."""
        e = cls.__new__(cls)
        e._text, e._sym, e._val, e._latex = text, None, None, latex
        return e

    def _info(self):
        if self._sym is None:
            if self._text in _INFINITY:
                self._sym, self._val = (), complex(_inf(self._text), 0)
            else:
                _, symbols, self._val = _engine(_sdomain.expr_info, self._text)
                self._sym = tuple(symbols)

    @property
    def _symbols(self):
        self._info()
        return self._sym

    @property
    def _value(self):
        self._info()
        return self._val

    @property
    def text(self):
        """The canonical text (what ``str()`` gives; the parser and SymPy read it)."""
        return self._text

    @property
    def free_symbols(self):
        """The names of the symbols in the expression, sorted (``('K', 's')``)."""
        return self._symbols

    @property
    def is_number(self):
        """True when the expression has no symbols (``float()``/``complex()`` work)."""
        return not self._symbols and self._value is not None

    def __str__(self):
        return self._text

    def __repr__(self):
        return f"{type(self).__name__}({self._text!r})"

    def sympy(self):
        """The expression as a SymPy object (parameters real symbols, s complex)."""
        return _convert(self._text)

    def _sympy_(self):  # sympy.sympify(e), and e in SymPy arithmetic
        return self.sympy()

    # The text's own methods (e.replace, e.startswith, "K" in e) act on the text, so code
    # that read the fields as strings keeps working; arithmetic is not string arithmetic.
    def __getattr__(self, name):
        if not name.startswith("_") and hasattr(str, name):
            return getattr(self._text, name)
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def __contains__(self, part):
        return part in self._text

    def _need_number(self):
        if self._symbols:
            raise TypeError(f"{self._text} has free symbols {', '.join(self._symbols)}: give them "
                            f"values with .evalf({self._symbols[0]}=...)")
        if self._value is None:
            raise TypeError(f"{self._text} has no numeric value")
        return self._value

    def __complex__(self):
        return complex(self._need_number())

    def __float__(self):
        v = self._need_number()
        if v.imag != 0 and abs(v.imag) > 1e-14 * max(1.0, abs(v.real)):
            raise TypeError(f"{self._text} is not real ({v}): use complex()")
        return float(v.real)

    def evalf(self, values=None, **kw):
        """Substitute values and evaluate: ``e.evalf(K=2)`` or ``e.evalf({"K": "1/2"})``.

        Returns a float when the result is real, a complex when not, and an Expr when
        symbols remain. Values may be numbers, Fractions, strings or Exprs (exact)."""
        values = dict(values or {}, **kw)
        if not values:
            if not self.is_number:
                return self
            v = complex(self)
            return v.real if v.imag == 0 else v
        unknown = [n for n in values if n not in self._symbols]
        if unknown:
            raise ValueError(f"{', '.join(unknown)} not in {self._text} (symbols: {', '.join(self._symbols) or 'none'})")
        if self._text in _INFINITY:
            return _inf(self._text)
        info = _engine(_sdomain.expr_subs, self._text, {k: _value_text(v) for k, v in values.items()})
        e = Expr._from_info(info)
        if not e.is_number:
            return e
        v = e._value
        return v.real if v.imag == 0 else v

    def subs(self, values=None, **kw):
        """The exact expression with names replaced (``e.subs(K="1/2")``): an Expr."""
        values = dict(values or {}, **kw)
        if self._text in _INFINITY or not values:
            return self
        return Expr._from_info(_engine(_sdomain.expr_subs, self._text,
                                       {k: _value_text(v) for k, v in values.items()}))

    def latex(self):
        """The expression in LaTeX (the course's notation: \\omega_n, \\zeta, j)."""
        if self._latex is None:
            if self._text in _INFINITY:
                self._latex = "\\infty" if self._text == "oo" else "-\\infty"
            else:
                self._latex = _engine(_sdomain.expr_latex, self._text)
        return self._latex

    def _repr_latex_(self):
        return "$" + self.latex() + "$"

    def __eq__(self, other):
        if isinstance(other, Expr):
            o = other._text
        else:
            try:
                o = _value_text(other) if not isinstance(other, str) else other
            except TypeError:
                return NotImplemented
        if self._text == o:
            return True
        if self._text in _INFINITY or o in _INFINITY:
            return False
        try:
            return bool(_engine(_sdomain.expr_equal, self._text, o))
        except Error:  # the other side is no expression (a string that does not parse)
            return False

    def __ne__(self, other):
        r = self.__eq__(other)
        return r if r is NotImplemented else not r

    def __hash__(self):
        return hash(self._text)


class Root(Expr):
    """A root (pole, zero) with its multiplicity.

    ``r.exact`` is True for a closed form (rational, radicals) and False for a numeric
    approximation (a polished float from the engine's root finder; the text is then that
    float). ``r.value`` / ``complex(r)`` is the complex value (None for a root with
    parameters: use ``r.evalf(K=...)``), ``r.multiplicity`` how often it is a root.

        >>> sdomain.tf("1/(s^2+2*s+5)").poles()
        [Root('-1 + 2*I'), Root('-1 - 2*I')]
    """

    __slots__ = ("exact", "multiplicity", "value")

    def __init__(self, text, exact=True, multiplicity=1, value=None, symbols=None):
        if symbols is None:
            super().__init__(text)
        else:
            self._set(text, tuple(symbols), value)
        self.exact = bool(exact)
        self.multiplicity = int(multiplicity)
        self.value = value if value is not None else self._value

    def __complex__(self):
        if self.value is not None and not self._symbols:
            return complex(self.value)
        return super().__complex__()

    def __repr__(self):
        extra = "" if self.exact else ", exact=False"
        extra += "" if self.multiplicity == 1 else f", multiplicity={self.multiplicity}"
        return f"Root({self._text!r}{extra})"
