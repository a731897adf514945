# SPDX-License-Identifier: BSD-3-Clause
"""Readable argument errors for the compiled module.

When no overload of a ``nanfsmc._core`` function accepts a call, pybind11 raises a TypeError that
lists every overload's signature (``simulate`` has 17: a 9 KB dump) and names no argument. Every
public function and method of the module is called through a thin wrapper here that, on that error
alone, binds the call to the listed signatures the way Python binds a call and says what is wrong:
an unexpected keyword (with the valid ones), a missing argument, too many positional arguments
(keyword-only constructors say so), or the first argument whose type fits no signature, with what
fits there given the arguments before it (``simulate``: which plant takes which controller). Every
other outcome, results and other errors, passes through unchanged; the signatures stay the
module's (the stubs and ``help()`` show them).
"""
from __future__ import annotations

import functools
import re
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

_MARKS = ("incompatible function arguments", "incompatible constructor arguments")


# ---- the signatures pybind11 lists ---------------------------------------------------------------

def _split_top(text: str, sep: str = ",") -> List[str]:
    """text split at the separators outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, "", []
    i = 0
    while i < len(text):
        ch = text[i]
        if quote:
            cur.append(ch)
            if ch == "\\" and i + 1 < len(text):
                cur.append(text[i + 1])
                i += 1
            elif ch == quote:
                quote = ""
        elif ch in "'\"":
            quote = ch
            cur.append(ch)
        elif ch in "([{<":
            depth += 1
            cur.append(ch)
        elif ch in ")]}>":
            depth -= 1
            cur.append(ch)
        elif depth == 0 and text.startswith(sep, i):
            parts.append("".join(cur))
            cur = []
            i += len(sep)
            continue
        else:
            cur.append(ch)
        i += 1
    parts.append("".join(cur))
    return [p.strip() for p in parts if p.strip()]


class _Param:
    __slots__ = ("name", "annotation", "has_default", "kind")

    def __init__(self, name: str, annotation: str, has_default: bool, kind: str):
        self.name, self.annotation, self.has_default, self.kind = name, annotation, has_default, kind


def _parse_signature(line: str) -> Optional[List[_Param]]:
    """The parameters of 'name(a: T, b: U = ..., *, c: V = ...) -> R' (None when unreadable)."""
    start = line.find("(")
    if start < 0:
        return None
    depth, end, quote = 0, -1, ""
    for i in range(start, len(line)):
        ch = line[i]
        if quote:
            if ch == quote:
                quote = ""
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth == 0:
                end = i
                break
    if end < 0:
        return None
    params: List[_Param] = []
    keyword_only = False
    for part in _split_top(line[start + 1:end]):
        if part == "*":
            keyword_only = True
            continue
        if part == "/":
            continue
        head, eq, _ = (part.partition(" = ") if " = " in part else part.partition("="))
        name, _, annotation = head.partition(":")
        name, annotation = name.strip(), annotation.strip() or "object"
        if name.startswith("**"):
            params.append(_Param(name[2:], annotation, True, "varkw"))
        elif name.startswith("*"):
            params.append(_Param(name[1:], annotation, True, "varargs"))
            keyword_only = True
        else:
            params.append(_Param(name, annotation, bool(eq), "keyword" if keyword_only else "positional"))
    return params


def _overloads(message: str) -> List[List[_Param]]:
    """The signatures listed in pybind11's message ('    1. (a: T, ...) -> R')."""
    out = []
    for line in message.splitlines():
        m = re.match(r"\s+\d+\.\s+(.*)$", line)
        if m:
            sig = _parse_signature(m.group(1))
            if sig is not None:
                out.append(sig)
    return out


# ---- does a value fit an annotation (pybind11's casters, approximately) -------------------------

_REAL = {"float", "typing.SupportsFloat", "typing.SupportsFloat | typing.SupportsIndex"}
_INT = {"int", "typing.SupportsInt", "typing.SupportsIndex", "typing.SupportsInt | typing.SupportsIndex"}


def _core_class(annotation: str) -> Optional[type]:
    from . import _core

    name = annotation.rsplit(".", 1)[-1]
    if annotation.startswith("nanfsmc._core.") or re.fullmatch(r"[A-Z]\w*", annotation):
        cls = getattr(_core, name, None)
        return cls if isinstance(cls, type) else None
    return None


def _fits(value: Any, annotation: str) -> Optional[bool]:
    """True / False when the value does or does not fit; None when this cannot tell."""
    a = annotation.strip()
    if a in ("object", "typing.Any", "Any", "handle"):
        return True
    if a in _REAL:
        return not isinstance(value, (str, bytes)) and (isinstance(value, (int, float)) or
                                                        hasattr(value, "__float__") or hasattr(value, "__index__"))
    if a in _INT:
        return not isinstance(value, float) and (isinstance(value, int) or hasattr(value, "__index__"))
    if a == "str":
        return isinstance(value, str)
    if a == "bool":
        return isinstance(value, bool) or type(value).__name__ == "bool_"
    if a == "None":
        return value is None
    if a.startswith(("dict", "typing.Dict")):
        return isinstance(value, dict)
    if a.startswith(("list", "collections.abc.Sequence", "typing.List", "typing.Sequence", "tuple")):
        return not isinstance(value, (str, bytes, dict)) and hasattr(value, "__len__")
    if a.startswith(("typing.Callable", "collections.abc.Callable")):
        return callable(value)
    parts = _split_top(a, "|")
    if len(parts) > 1:
        verdicts = [_fits(value, p) for p in parts]
        return True if any(v is True for v in verdicts) else (None if None in verdicts else False)
    cls = _core_class(a)
    if cls is not None:
        return isinstance(value, cls)
    return None


def _describe(annotation: str) -> str:
    a = annotation.strip()
    if a in _REAL:
        return "a real number"
    if a in _INT:
        return "an integer"
    if a == "str":
        return "a str"
    if a == "bool":
        return "a bool"
    if a.startswith(("list", "collections.abc.Sequence", "typing.List", "typing.Sequence")):
        inner = a[a.find("[") + 1:-1] if "[" in a else ""
        return "a sequence" + (f" of {_describe(inner).split(' ', 1)[-1]}s" if inner else "")
    if a.startswith(("dict", "typing.Dict")):
        return "a dict"
    if a.startswith(("typing.Callable", "collections.abc.Callable")):
        return "a callable"
    if a.startswith(("numpy.", "typing.Annotated")):
        return "an array"
    parts = _split_top(a, "|")
    if len(parts) > 1:
        return _either([_describe(p) for p in parts])
    cls = _core_class(a)
    return cls.__name__ if cls is not None else a


def _either(words: Sequence[str]) -> str:
    words = list(dict.fromkeys(words))
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def _got(value: Any) -> str:
    """'str '1'', 'float 0.012', 'PosixPath('a.csv')', 'MimoNanfsmc' (long reprs left out)."""
    r, name = repr(value), type(value).__name__
    if len(r) > 40 or r.startswith("<"):
        return name
    return r if r.startswith(name + "(") else f"{name} {r}"


# ---- binding a call to one signature ---------------------------------------------------------------

class _Mismatch:
    """Why one signature does not take the call: a problem of its shape (kind 'shape', text), or the
    first argument whose type does not fit (kind 'type', at index `depth` of the signature)."""

    def __init__(self, kind: str, text: str = "", depth: int = 0, param: Optional[_Param] = None,
                 value: Any = None, bound: Optional[List[Tuple[_Param, Any]]] = None):
        self.kind, self.text, self.depth, self.param, self.value = kind, text, depth, param, value
        self.bound = bound or []


def _bind(params: List[_Param], args: Sequence[Any], kwargs: Dict[str, Any],
          keywords: Sequence[str] = ()) -> _Mismatch:
    """keywords: the names a **kwargs takes (a class's __signature__), for the message."""
    positional = [p for p in params if p.kind == "positional"]
    named = {p.name: p for p in params if p.kind in ("positional", "keyword")}
    varargs = any(p.kind == "varargs" for p in params)
    varkw = any(p.kind == "varkw" for p in params)
    if len(args) > len(positional) and not varargs:
        shown = ", ".join(_got(a) for a in args[len(positional):])
        plural = "s" if len(args) > 1 else ""
        if not positional and not named and not varkw:
            return _Mismatch("shape", f"takes no arguments, got {len(args)} positional argument{plural} ({shown})")
        if not positional:
            names = list(named) or list(keywords)
            return _Mismatch("shape", f"takes keyword arguments only, got {len(args)} positional argument"
                                      f"{plural} ({shown})" + (f"; its keywords: {', '.join(names)}" if names else ""))
        names = ", ".join(p.name for p in positional)
        return _Mismatch("shape", f"takes at most {len(positional)} positional argument"
                                  f"{'s' if len(positional) > 1 else ''} ({names}), got {len(args)}")
    values: Dict[str, Any] = {p.name: a for p, a in zip(positional, args)}
    for k, v in kwargs.items():
        if k in values:
            return _Mismatch("shape", f"got multiple values for argument '{k}'")
        if k in named:
            values[k] = v
        elif not varkw:
            return _Mismatch("shape", f"got an unexpected keyword argument '{k}' (valid: {', '.join(named)})",
                             param=_Param(k, "", False, "unknown"))
    missing = [p.name for p in named.values() if not p.has_default and p.name not in values]
    if missing:
        which = ", ".join(f"'{m}'" for m in missing)
        return _Mismatch("shape", f"missing required argument{'s' if len(missing) > 1 else ''} {which}")
    bound: List[Tuple[_Param, Any]] = []
    for i, p in enumerate(q for q in params if q.name in values):
        v = values[p.name]
        if _fits(v, p.annotation) is False:
            return _Mismatch("type", depth=i, param=p, value=v, bound=bound)
        bound.append((p, v))
    return _Mismatch("none", bound=bound)


def _pairs(sigs: List[List[_Param]], depth: int, name: str) -> str:
    """'CoupledTank or DcMotorArm -> Nanfsmc, Ansmc or Pid; ...': what the argument `name` may be for
    each type of the argument before it."""
    table: Dict[str, List[str]] = {}
    for s in sigs:
        real = [p for p in s if p.kind in ("positional", "keyword")]
        if len(real) <= depth or real[depth].name != name:
            continue
        key = _describe(real[depth - 1].annotation)
        table.setdefault(key, []).append(_describe(real[depth].annotation))
    groups: Dict[Tuple[str, ...], List[str]] = {}
    for k, v in table.items():
        groups.setdefault(tuple(dict.fromkeys(v)), []).append(k)
    return "; ".join(f"{_either(ks)} -> {', '.join(vs)}" for vs, ks in groups.items())


def explain(where: str, message: str, args: Sequence[Any], kwargs: Dict[str, Any],
            method: bool = False, keywords: Sequence[str] = ()) -> Optional[str]:
    """What a failed call did wrong, from pybind11's message; None when the message is not one of the
    argument-mismatch messages or lists no readable signature. method: args[0] is the instance (a
    method's self, which a constructor's listed signature omits); keywords: the names a **kwargs
    takes."""
    if not any(m in message for m in _MARKS):
        return None
    sigs = _overloads(message)
    if not sigs:
        return None
    if method and args:
        args = args[1:]
    sigs = [[p for p in s if p.name != "self"] for s in sigs]
    results = [_bind(s, args, kwargs, keywords) for s in sigs]
    typed = [r for r in results if r.kind == "type"]
    if typed:
        depth = max(r.depth for r in typed)
        best = [r for r in typed if r.depth == depth]
        p, v = best[0].param, best[0].value
        assert p is not None
        expected = _either([_describe(r.param.annotation) for r in best if r.param is not None])
        anywhere = _either([_describe(q.annotation) for s in sigs for q in s if q.name == p.name])
        if depth > 0 and expected != anywhere:  # what fits depends on the arguments before it
            before, bv = best[0].bound[-1]
            return (f"{where}: a {type(bv).__name__} {before.name} takes {p.name} {expected}, got {_got(v)} "
                    f"({before.name} -> {p.name}: {_pairs(sigs, depth, p.name)})")
        return f"{where}: argument '{p.name}' must be {expected}, got {_got(v)}"
    shape = [r for r in results if r.kind == "shape"]
    if shape and len(shape) == len(results):
        unknown = [r for r in shape if r.param is not None and r.param.kind == "unknown"]
        if len(unknown) == len(shape) and len(sigs) > 1:
            names = list(dict.fromkeys(p.name for s in sigs for p in s if p.kind in ("positional", "keyword")))
            return (f"{where} got an unexpected keyword argument '{unknown[0].param.name}' "
                    f"(valid: {', '.join(names)})")
        return f"{where} {shape[0].text}"
    # every argument fits a signature's types as far as they can be told here: a value out of the
    # range of a C++ integer, or a type this cannot check
    for r in results:
        for p, v in r.bound:
            if p.annotation in _INT and isinstance(v, int) and not -2**31 <= v < 2**31:
                return f"{where}: argument '{p.name}' is out of range: {v}"
    sig = ", ".join(f"{p.name}: {_describe(p.annotation)}" for p in sigs[0])
    return f"{where}: the arguments do not fit ({sig})"


# ---- the wrappers ---------------------------------------------------------------------------------

def wrap(func: Callable[..., Any], where: str, method: bool = False,
         keywords: Callable[[], Sequence[str]] = lambda: ()) -> Callable[..., Any]:
    """func with pybind11's argument-mismatch TypeError replaced by explain()'s (method: func is
    called with the instance first; keywords(): the names its **kwargs takes)."""

    # unannotated (*args, **kwargs) and the compiled docstring: introspection (pybind11-stubgen,
    # help()) reads the signatures from the docstring as for the compiled function itself
    @functools.wraps(func, assigned=("__module__", "__name__", "__qualname__", "__doc__"), updated=())
    def call(*args, **kwargs):  # type: ignore[no-untyped-def]
        try:
            return func(*args, **kwargs)
        except TypeError as e:
            # pybind11's own mismatch of this call only (not one raised inside it, e.g. by a callback)
            text = explain(where, str(e), args, kwargs, method, keywords()) if str(e).startswith(own) else None
            if text is None:
                raise
        raise TypeError(text)

    own = f"{getattr(func, '__name__', '')}(): "

    call.__nanfsmc_wrapped__ = func  # type: ignore[attr-defined]
    return call


def _is_binding(obj: Any) -> bool:
    return type(obj).__name__ in ("builtin_function_or_method", "instancemethod")


def _keywords(cls: type) -> List[str]:
    """The keywords of a class whose constructor takes **kwargs from a field table (its __signature__)."""
    sig = vars(cls).get("__signature__")
    return list(sig.parameters) if sig is not None else []


def install(namespace: Dict[str, Any], core: Any) -> None:
    """Wraps every compiled function of `namespace` (the package's names) and every compiled method
    (``__init__`` and the public ones, static ones too) of every class of `core`."""
    for name, obj in list(namespace.items()):
        if _is_binding(obj) and getattr(obj, "__module__", None) == core.__name__:
            namespace[name] = w = wrap(obj, f"{name}()")
            w.__module__, w.__qualname__ = namespace["__name__"], name  # pickle finds it where it is
    for cls_name, cls in vars(core).items():
        if not isinstance(cls, type) or type(cls).__name__ != "pybind11_type":
            continue
        for name, member in list(vars(cls).items()):
            if name != "__init__" and name.startswith("_"):
                continue
            where = f"{cls_name}()" if name == "__init__" else f"{cls_name}.{name}()"
            if isinstance(member, staticmethod) and _is_binding(member.__func__):
                w = wrap(member.__func__, where)
                setattr(cls, name, staticmethod(w))
            elif _is_binding(member):
                keywords = functools.partial(_keywords, cls) if name == "__init__" else (lambda: ())
                w = wrap(getattr(cls, name), where, method=True, keywords=keywords)
                setattr(cls, name, w)
            else:
                continue
            w.__module__, w.__qualname__ = core.__name__, f"{cls_name}.{name}"


def unwrapped(obj: Any) -> Any:
    """The compiled function under a wrapper (for introspection)."""
    return getattr(obj, "__nanfsmc_wrapped__", obj)


__all__: List[str] = []
