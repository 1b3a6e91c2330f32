"""Run a tactics2d installation on kinetics2d's physics: one line switches it, one undoes it.

::

    import kinetics2d.tactics2d
    kinetics2d.tactics2d.install()       # tactics2d's vehicles, pedestrians, cyclists and
    env = ParkingEnv(render_mode="none")  # environments now build kinetics2d's models

``install()`` puts kinetics2d's ``PointMass``, ``SingleTrackKinematics``,
``SingleTrackDynamics`` and ``SingleTrackDrift`` in place of tactics2d's in every imported
tactics2d module that holds them (``tactics2d.physics``, the modules that define them, and
every module that imported them, such as ``tactics2d.envs.parking`` or
``tactics2d.participant.element.vehicle``), and in the default values of tactics2d's functions
and methods (``Vehicle.build_physics_model(model_class=SingleTrackKinematics)``). Modules
imported later get kinetics2d's classes from ``tactics2d.physics``. It registers the four
classes as virtual subclasses of ``tactics2d.physics.PhysicsModelBase`` (an ``abc.ABC``), so
``isinstance(model, PhysicsModelBase)`` holds. A model built before ``install()`` stays
tactics2d's: install before building vehicles or environments.

``uninstall()`` undoes it exactly: every tactics2d module attribute and default value that
holds one of kinetics2d's classes gets tactics2d's class back (also in the modules imported
while installed), and ``PhysicsModelBase``'s registry and caches are as before.
``installed()`` is the context manager of the two.

The models take tactics2d 0.1.9's keywords; a step given a tactics2d ``State`` returns a
tactics2d ``State`` (see ``kinetics2d.State``). tactics2d is imported by ``install()`` only.
"""

from __future__ import annotations

import abc
import contextlib
import importlib
import sys
import types
from typing import Any, Dict, Iterator, List, Set, Tuple

from . import _kinetics2d

__all__ = ["NAMES", "install", "installed", "is_installed", "originals", "uninstall"]

#: The classes of ``tactics2d.physics`` that kinetics2d replaces.
NAMES: Tuple[str, ...] = ("PointMass", "SingleTrackKinematics", "SingleTrackDynamics", "SingleTrackDrift")

_OURS: Dict[str, type] = {name: getattr(_kinetics2d, name) for name in NAMES}

# tactics2d's classes by name, captured by the first install().
_ORIGINALS: Dict[str, type] = {}
# The classes install() registered with PhysicsModelBase (not those registered before it).
_REGISTERED: List[type] = []
_INSTALLED = False


def _physics() -> types.ModuleType:
    try:
        return importlib.import_module("tactics2d.physics")
    except ImportError as e:
        raise ImportError(f"kinetics2d.tactics2d.install() needs tactics2d installed: {e}") from e


def originals() -> Dict[str, type]:
    """tactics2d's own four physics classes by name (imports tactics2d), also while installed."""
    if not _ORIGINALS:
        physics = _physics()
        for name in NAMES:
            cls = getattr(physics, name)
            if cls is _OURS[name]:  # pragma: no cover - installed by someone else
                raise RuntimeError(f"tactics2d.physics.{name} is already kinetics2d's")
            _ORIGINALS[name] = cls
    return dict(_ORIGINALS)


def is_installed() -> bool:
    """Whether ``install()`` is in effect."""
    return _INSTALLED


def _tactics2d_modules() -> List[types.ModuleType]:
    return [
        m
        for name, m in list(sys.modules.items())
        if isinstance(m, types.ModuleType) and (name == "tactics2d" or name.startswith("tactics2d."))
    ]


def _functions(modules: List[types.ModuleType]) -> Iterator[Any]:
    """Every function defined in ``modules``: module level, and the methods (static and class
    methods included) of their classes, nested classes too."""
    seen: Set[int] = set()

    def visit(namespace: Dict[str, Any], owner: str) -> Iterator[Any]:
        for value in list(namespace.values()):
            if isinstance(value, (staticmethod, classmethod)):
                value = value.__func__
            if id(value) in seen:
                continue
            if isinstance(value, types.FunctionType) and str(value.__module__).startswith(owner):
                seen.add(id(value))
                yield value
            elif isinstance(value, type) and str(value.__module__).startswith(owner):
                seen.add(id(value))
                yield from visit(dict(vars(value)), owner)

    for module in modules:
        yield from visit(dict(vars(module)), "tactics2d")


def _swap(mapping: Dict[int, type]) -> int:
    """Replaces, in every imported tactics2d module and function default, each value whose id is
    a key of ``mapping`` by the class it maps to. Returns the number of replacements."""
    count = 0
    modules = _tactics2d_modules()
    for module in modules:
        for attr, value in list(vars(module).items()):
            if id(value) in mapping:
                setattr(module, attr, mapping[id(value)])
                count += 1
    for fn in _functions(modules):
        defaults = fn.__defaults__
        if defaults and any(id(d) in mapping for d in defaults):
            fn.__defaults__ = tuple(mapping.get(id(d), d) for d in defaults)
            count += 1
        kwdefaults = fn.__kwdefaults__
        if kwdefaults and any(id(d) in mapping for d in kwdefaults.values()):
            fn.__kwdefaults__ = {k: mapping.get(id(d), d) for k, d in kwdefaults.items()}
            count += 1
    return count


def _abc_registry(cls: type) -> Set[type]:
    """The classes registered with the ABC ``cls`` (CPython's ``_abc`` or ``_py_abc``)."""
    try:
        from _abc import _get_dump  # type: ignore[import-not-found]

        refs = _get_dump(cls)[0]
    except ImportError:  # pragma: no cover - PyPy and other implementations
        refs = getattr(cls, "_abc_registry").data
    return {c for c in (r() for r in refs) if c is not None}


def _clear_abc_caches(base: type) -> None:
    for cls in base.__mro__:
        if isinstance(cls, abc.ABCMeta):
            cls._abc_caches_clear()  # type: ignore[attr-defined]


def install() -> None:
    """Puts kinetics2d's classes in place of tactics2d's (see the module documentation).
    Imports tactics2d; calling it again while installed covers the modules imported since."""
    global _INSTALLED
    physics = _physics()
    theirs = originals()
    _swap({id(theirs[name]): _OURS[name] for name in NAMES})
    base = getattr(physics, "PhysicsModelBase", None)
    if isinstance(base, abc.ABCMeta):
        for name in NAMES:
            ours = _OURS[name]
            if ours not in _abc_registry(base) and ours not in _REGISTERED:
                base.register(ours)
                _REGISTERED.append(ours)
    _INSTALLED = True


def uninstall() -> None:
    """Undoes ``install()`` (see the module documentation); nothing happens when not installed."""
    global _INSTALLED
    if not _INSTALLED:
        return
    theirs = originals()
    _swap({id(_OURS[name]): theirs[name] for name in NAMES})
    base = getattr(_physics(), "PhysicsModelBase", None)
    if _REGISTERED and isinstance(base, abc.ABCMeta):
        keep = _abc_registry(base) - set(_REGISTERED)
        base._abc_registry_clear()  # type: ignore[attr-defined]
        for cls in keep:
            base.register(cls)
        _clear_abc_caches(base)
    _REGISTERED.clear()
    _INSTALLED = False


@contextlib.contextmanager
def installed() -> Iterator[None]:
    """``with installed(): ...`` runs the block on kinetics2d's physics; an installation made
    before the block is left in place."""
    was = _INSTALLED
    install()
    try:
        yield
    finally:
        if not was:
            uninstall()

