"""Record classes, the one way glslx defines them: the subset of
:mod:`dataclasses` that glslx uses, built at a fraction of the import cost.

``glslx check`` runs as a pre-commit hook, once per commit, so its start-up
time is felt.  Importing :mod:`dataclasses` pulls in :mod:`inspect` (and
with it ``ast``, ``dis`` and ``tokenize``), and building a class with it
compiles its methods one class at a time; over the hundred records of the
check path that was a tenth of the hook's start-up.  :func:`record` makes
the same classes, and compiles the methods of every record of a module in
one batch, the first time any of them is instantiated.

Supported, with the meaning :func:`dataclasses.dataclass` gives them:
``frozen``, ``slots``, ``eq``, ``order``, ``kw_only``, ``init``, ``repr``;
fields with defaults or :func:`field` (``default``, ``default_factory``,
``repr``, ``compare``); ``__post_init__``; fields inherited from record
base classes; methods written in the class body are never replaced.

>>> @record(frozen=True, slots=True)
... class Point:
...     x: int
...     y: int = 0
>>> Point(1) == Point(1, 0), hash(Point(1)) == hash(Point(1, 0)), Point(2)
(True, True, Point(x=2, y=0))
"""

from __future__ import annotations

from .codecache import compile_cached

__all__ = ["record", "field", "fields", "replace", "FrozenInstanceError"]

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Any, dataclass_transform
else:  # only type checkers read it (typing has it from Python 3.11)
    def dataclass_transform(**_):
        return lambda function: function

_MISSING = object()


class FrozenInstanceError(AttributeError):
    """Assignment to a field of a frozen record."""


class Field:
    """One field of a record (see :func:`field`)."""

    __slots__ = ("name", "default", "default_factory", "repr", "compare", "kw_only")

    def __init__(self, default=_MISSING, default_factory=_MISSING, repr=True, compare=True):
        if default is not _MISSING and default_factory is not _MISSING:
            raise ValueError("a field cannot have both a default and a default_factory")
        self.name = ""
        self.default = default
        self.default_factory = default_factory
        self.repr = repr
        self.compare = compare
        self.kw_only = False

    @property
    def has_default(self) -> bool:
        return self.default is not _MISSING or self.default_factory is not _MISSING


def field(*, default=_MISSING, default_factory=_MISSING, repr=True, compare=True) -> Any:
    """A field with options, as :func:`dataclasses.field` (typed ``Any`` as
    that is: the annotation of the field it is assigned to gives its type)."""
    return Field(default, default_factory, repr, compare)


def fields(record_or_class) -> tuple[Field, ...]:
    """The fields of a record class or instance, in order."""
    cls = record_or_class if isinstance(record_or_class, type) else type(record_or_class)
    return cls.__record_fields__


def replace(obj, /, **changes):
    """A copy of record ``obj`` with the fields in ``changes`` replaced, as
    :func:`dataclasses.replace`."""
    cls = type(obj)
    values = {f.name: getattr(obj, f.name) for f in cls.__record_fields__}
    unknown = sorted(changes.keys() - values.keys())
    if unknown:
        raise TypeError(f"{cls.__qualname__} has no field {unknown[0]!r}")
    values.update(changes)
    return cls(**values)


class _Options:
    __slots__ = ("frozen", "eq", "order", "init", "repr")

    def __init__(self, frozen, eq, order, init, repr):
        self.frozen, self.eq, self.order, self.init, self.repr = frozen, eq, order, init, repr


#: Records whose methods are not compiled yet, by module.
_PENDING: dict[str, list[type]] = {}


@dataclass_transform(field_specifiers=(field, Field))
def record(cls=None, /, *, frozen=False, slots=False, eq=True, order=False, kw_only=False, init=True, repr=True):
    """Make ``cls`` a record class (the decorator; see the module docstring)."""

    def wrap(cls):
        return _make(cls, _Options(frozen, eq, order, init, repr), slots, kw_only)

    return wrap if cls is None else wrap(cls)


def _make(cls, options: _Options, slots: bool, kw_only: bool):
    inherited: dict[str, Field] = {}
    for base in reversed(cls.__mro__[1:]):
        for f in getattr(base, "__record_fields__", ()):
            inherited[f.name] = f
    own: list[Field] = []
    for name, annotation in cls.__dict__.get("__annotations__", {}).items():
        if isinstance(annotation, str) and annotation.startswith(("ClassVar", "typing.ClassVar")):
            continue
        value = cls.__dict__.get(name, _MISSING)
        f = value if isinstance(value, Field) else Field(default=value)
        f.name = name
        f.kw_only = kw_only
        own.append(f)
        inherited.pop(name, None)
    all_fields = tuple(inherited.values()) + tuple(own)

    namespace = dict(cls.__dict__)
    for f in own:  # defaults live in __init__, not as class attributes (they would clash with slots)
        namespace.pop(f.name, None)
    # The old class's descriptors would refuse the new class's instances
    # (``vars()``, pickle); ``type()`` makes fresh ones.
    namespace.pop("__dict__", None)
    namespace.pop("__weakref__", None)
    if slots:
        namespace["__slots__"] = tuple(f.name for f in own)
    namespace["__record_fields__"] = all_fields
    namespace["__record_options__"] = options
    if options.eq and "__eq__" in namespace and "__hash__" not in namespace:
        namespace["__hash__"] = None  # as Python does for a class that defines __eq__
    new = type(cls)(cls.__name__, cls.__bases__, namespace)
    new.__qualname__ = cls.__qualname__
    if options.eq and "__hash__" not in cls.__dict__:
        new.__hash__ = _first_hash if options.frozen else None
    if options.frozen and "__setstate__" not in cls.__dict__:
        new.__setstate__ = _frozen_setstate  # pickle (the check cache, worker processes)
    _PENDING.setdefault(cls.__module__, []).append(new)
    if options.init and "__init__" not in cls.__dict__:
        new.__init__ = _first_init  # the module's batch is compiled on first use
    else:
        _compile(cls.__module__)  # instances may appear without our __init__: compile now
    return new


def _frozen_setstate(self, state) -> None:
    """Unpickling a frozen record: ``state`` is its ``__dict__``, or
    ``(dict, slots)`` for a record with slots."""
    if isinstance(state, tuple):
        values = dict(state[0] or {})
        values.update(state[1] or {})
    else:
        values = state or {}
    for name, value in values.items():
        object.__setattr__(self, name, value)


def _compile_for(cls) -> None:
    for klass in cls.__mro__:
        if klass.__module__ in _PENDING:
            _compile(klass.__module__)


def _first_init(self, *args, **kwargs):
    _compile_for(type(self))
    type(self).__init__(self, *args, **kwargs)


def _first_hash(self):
    _compile_for(type(self))
    return type(self).__hash__(self)


def _compile(module: str) -> None:
    """Compile the methods of every pending record of ``module`` (and of the
    modules its records inherit from) in one ``exec``."""
    pending = _PENDING.pop(module, [])
    for cls in pending:
        for base in cls.__mro__[1:]:
            if base.__module__ in _PENDING:
                _compile(base.__module__)
    if not pending:
        return
    source: list[str] = []
    env: dict = {"_MISSING": _MISSING, "_FrozenInstanceError": FrozenInstanceError, "_setattr": object.__setattr__}
    plan = []
    for index, cls in enumerate(pending):
        methods = _methods(cls, index, env)
        plan.append((cls, methods))
        for _, text in methods:
            source.append(text)
    code = compile_cached("\n".join(source), module, f"records of {module}")
    exec(code, env)  # noqa: S102 - generated from field names only
    for cls, methods in plan:
        for attribute, text in methods:
            function = env[text.split("(", 1)[0][4:]]
            function.__qualname__ = f"{cls.__qualname__}.{attribute}"
            setattr(cls, attribute, function)


def _methods(cls, index: int, env: dict) -> list[tuple[str, str]]:
    """``(attribute, def-text)`` for each method ``cls`` needs."""
    options: _Options = cls.__record_options__
    fs = cls.__record_fields__
    out: list[tuple[str, str]] = []
    own = cls.__dict__
    if options.init and own.get("__init__") is _first_init:
        positional = [f for f in fs if not f.kw_only]
        keyword = [f for f in fs if f.kw_only]
        params = []
        for f in positional + keyword:
            if keyword and f is keyword[0]:
                params.append("*")
            if f.default is not _MISSING:
                env[f"_d{index}_{f.name}"] = f.default
                params.append(f"{f.name}=_d{index}_{f.name}")
            elif f.default_factory is not _MISSING:
                env[f"_f{index}_{f.name}"] = f.default_factory
                params.append(f"{f.name}=_MISSING")
            else:
                params.append(f.name)
        body = []
        for f in fs:
            value = f.name
            if f.default_factory is not _MISSING:
                value = f"_f{index}_{f.name}() if {f.name} is _MISSING else {f.name}"
            setter = _slot_setter(cls, f.name) if options.frozen else None
            if setter is not None:  # the slot's own descriptor: no attribute lookup per field
                env[f"_s{index}_{f.name}"] = setter
                body.append(f"_s{index}_{f.name}(self, {value})")
            else:
                body.append(f"_setattr(self, {f.name!r}, {value})" if options.frozen else f"self.{f.name} = {value}")
        if "__post_init__" in dir(cls):
            body.append("self.__post_init__()")
        text = f"def _init{index}(self{''.join(', ' + p for p in params)}):\n    " + ("\n    ".join(body) or "pass")
        out.append(("__init__", text))
    if options.repr and "__repr__" not in own:
        shown = [f for f in fs if f.repr]
        parts = ", ".join(f"{f.name}={{self.{f.name}!r}}" for f in shown)
        out.append(("__repr__", f"def _repr{index}(self):\n    return f'{{type(self).__qualname__}}({parts})'"))
    compared = [f for f in fs if f.compare]
    key = "(" + "".join(f"self.{f.name}, " for f in compared) + ")"
    other = "(" + "".join(f"other.{f.name}, " for f in compared) + ")"
    if options.eq and "__eq__" not in own:
        out.append(("__eq__", f"def _eq{index}(self, other):\n    if other.__class__ is not self.__class__:\n"
                              f"        return NotImplemented\n    return {key} == {other}"))
    if options.eq and options.frozen and own.get("__hash__") is _first_hash:
        out.append(("__hash__", f"def _hash{index}(self):\n    return hash({key})"))
    if options.order:
        for name, op in (("__lt__", "<"), ("__le__", "<="), ("__gt__", ">"), ("__ge__", ">=")):
            if name not in own:
                out.append((name, f"def _{name.strip('_')}{index}(self, other):\n"
                                  f"    if other.__class__ is not self.__class__:\n        return NotImplemented\n"
                                  f"    return {key} {op} {other}"))
    if options.frozen:
        for name in ("__setattr__", "__delattr__"):
            if name not in own:
                out.append((name, f"def _{name.strip('_')}{index}(self, name, *value):\n"
                                  f"    raise _FrozenInstanceError(f'cannot assign to field {{name!r}}')"))
    return out


def _slot_setter(cls, name: str):
    """The ``__set__`` of the slot ``name`` of ``cls`` (from the class that
    declares it), or None when ``name`` is not a slot there: what
    ``object.__setattr__`` would call, without looking the name up."""
    for klass in cls.__mro__:
        if name in klass.__dict__:
            descriptor = klass.__dict__[name]
            return descriptor.__set__ if type(descriptor) is _MEMBER_DESCRIPTOR else None
    return None


class _Slotted:
    __slots__ = ("slot",)


_MEMBER_DESCRIPTOR = type(_Slotted.__dict__["slot"])


def compile_all() -> None:
    """Compile every pending record now (tests; not needed in normal use)."""
    for module in list(_PENDING):
        _compile(module)

