"""The inverse Laplace transform in-process: ``sdomain.ilaplace(F)`` builds its result from
the engine's inverse_result directly (no JSON text, no LaTeX until asked); with ``steps=True``
or any other option it runs the ``ilaplace`` command, which also writes the derivation."""
from . import _core, _sdomain
from ._expr import Expr

__all__ = ["ilaplace"]

_command = _core._command("ilaplace")

# the fields of an inverse result (and of each case, term, impulse) that are expressions
_EXPRESSION_FIELDS = ("input", "result", "expansion", "initial_value", "final_value", "pole", "factor",
                      "time_function", "coefficient", "delay")


def _exact(value, key=""):
    if isinstance(value, list):
        return [_exact(v, key) for v in value]
    if isinstance(value, dict):
        return {k: _exact(v, k) for k, v in value.items()}
    if isinstance(value, str) and (key in _EXPRESSION_FIELDS or key == "coefficients"):
        return Expr._canonical(value)
    return value


def ilaplace(F, assume=None, steps=False, **options):
    """The inverse Laplace transform f(t) of F(s), exact and in real form.

    ``F`` is a string or a TransferFunction (its assumptions come along); ``assume`` adds
    conditions (``assume=["zeta>1"]``). Returns a Result with the ``ilaplace`` command's
    JSON fields: ``result`` (f(t), an Expr), ``terms`` (each pole with its coefficients and
    time function), ``impulses``, ``expansion``, ``initial_value``, ``final_value``, and
    ``cases`` when the answer depends on the parameters. ``.latex()``, ``.markdown()`` and
    Jupyter's display run the command for the typeset derivation only when asked.

        >>> sdomain.ilaplace("3/(s*(s^2+2*s+5))").result
        Expr('3/5 - 3/5*exp(-t)*cos(2*t) - 3/10*exp(-t)*sin(2*t)')
    """
    given = [assume] if isinstance(assume, str) else list(assume or [])
    opts = _core._with_assumptions((F,), dict(options, assume=given) if given else dict(options))
    if steps or set(opts) - {"assume"}:
        return _command(F, steps=steps, **opts)
    status, fields = _sdomain.ilaplace(str(F), list(opts.get("assume", [])))
    if status != 0:
        # the command reads some inputs this fast path does not (constants set aside), and
        # gives the error with its column otherwise
        return _command(F, **opts)
    return _InverseResult("ilaplace", (F,), opts, fields)


class _InverseResult(_core.Result):
    """The result of the fast path: each field turned into exact values (Expr) when it is
    first read, not all of them when the result is made."""

    def __init__(self, command, args, options, data):
        super().__init__(command, args, options, data)
        self._wrapped = set()

    def _field(self, name):
        data = self.__dict__["_data"]
        if name in data and name not in self._wrapped:
            data[name] = _exact(data[name], name)
            self._wrapped.add(name)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        self._field(name)
        return super().__getattr__(name)

    def __getitem__(self, key):
        self._field(key)
        return super().__getitem__(key)

    def json(self):
        for name in list(self._data):
            self._field(name)
        return self._data
