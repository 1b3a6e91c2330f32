"""``kinetics2d.tactics2d.install()``: our classes in place of tactics2d's in every tactics2d
module and default value that holds them, virtual subclasses of ``PhysicsModelBase``;
``uninstall()`` restores everything exactly, also in modules imported while installed."""

import abc
import sys
import types

import pytest

import kinetics2d as k

physics = pytest.importorskip("tactics2d.physics")
import kinetics2d.tactics2d as kt  # noqa: E402
import tactics2d.envs  # noqa: E402,F401  (the modules that hold the classes)
import tactics2d.participant.element  # noqa: E402,F401

OURS = {name: getattr(k, name) for name in kt.NAMES}


def tactics2d_modules():
    return {name: m for name, m in sys.modules.items()
            if isinstance(m, types.ModuleType) and (name == "tactics2d" or name.startswith("tactics2d."))}


def snapshot():
    """Every attribute of every tactics2d module and every default value of the functions and
    methods in them (by identity), and PhysicsModelBase's registry."""
    attrs, defaults = {}, {}
    for name, m in tactics2d_modules().items():
        for attr, value in vars(m).items():
            attrs[(name, attr)] = id(value)
            objs = [value] + (list(vars(value).values()) if isinstance(value, type) else [])
            for obj in objs:
                fn = getattr(obj, "__func__", obj)
                if isinstance(fn, types.FunctionType):
                    defaults[(name, attr, fn.__qualname__)] = (
                        tuple(map(id, fn.__defaults__ or ())), tuple(map(id, (fn.__kwdefaults__ or {}).values())))
    return attrs, defaults, kt._abc_registry(physics.PhysicsModelBase)


@pytest.fixture(autouse=True)
def never_left_installed():
    yield
    kt.uninstall()
    assert not kt.is_installed()


def test_install_puts_ours_everywhere():
    from tactics2d.envs import parking, racing
    from tactics2d.participant.element import cyclist, pedestrian, vehicle

    theirs = kt.originals()
    assert theirs["SingleTrackKinematics"].__module__ == "tactics2d.physics.single_track_kinematics"
    with kt.installed():
        assert kt.is_installed()
        for name in kt.NAMES:
            assert getattr(physics, name) is OURS[name]
        assert parking.SingleTrackKinematics is racing.SingleTrackKinematics is k.SingleTrackKinematics
        assert vehicle.SingleTrackDynamics is k.SingleTrackDynamics and vehicle.SingleTrackDrift is k.SingleTrackDrift
        assert cyclist.SingleTrackKinematics is k.SingleTrackKinematics and pedestrian.PointMass is k.PointMass
        assert sys.modules["tactics2d.physics.point_mass"].PointMass is k.PointMass
        # The default model class of Vehicle.build_physics_model, bound when it was defined.
        assert vehicle.Vehicle.build_physics_model.__defaults__ == (k.SingleTrackKinematics,)
        # No tactics2d module attribute holds one of tactics2d's physics classes any more.
        left = [(n, a) for n, m in tactics2d_modules().items() for a, v in vars(m).items()
                if any(v is c for c in theirs.values())]
        assert left == []
        # Virtual subclasses of tactics2d's abstract base.
        for cls in OURS.values():
            assert issubclass(cls, physics.PhysicsModelBase)
        assert isinstance(k.SingleTrackKinematics(1.0, 1.0), physics.PhysicsModelBase)
        assert kt.originals() == theirs  # still tactics2d's own, for comparisons
    assert physics.SingleTrackKinematics is theirs["SingleTrackKinematics"]


def test_uninstall_restores_exactly_also_modules_imported_while_installed():
    before = snapshot()
    base = physics.PhysicsModelBase
    assert not isinstance(k.PointMass(), base)
    kt.install()
    # A tactics2d module imported while installed picks ours up, in attributes and defaults.
    late = types.ModuleType("tactics2d._kinetics2d_late_import")
    sys.modules[late.__name__] = late
    try:
        exec("from tactics2d.physics import PointMass as PM\n"
             "def build(cls=PM, *, other=PM):\n    return cls\n"
             "class Maker:\n    @staticmethod\n    def make(cls=PM):\n        return cls\n",
             vars(late))
        assert late.PM is k.PointMass and late.build() is k.PointMass and late.Maker.make() is k.PointMass
        kt.install()  # again: nothing changes
        kt.uninstall()
        theirs = kt.originals()["PointMass"]
        assert late.PM is theirs and late.build() is theirs and late.build.__kwdefaults__["other"] is theirs
        assert late.Maker.make() is theirs
    finally:
        del sys.modules[late.__name__]
    assert snapshot() == before
    assert not isinstance(k.PointMass(), base)
    assert not issubclass(k.PointMass, abc.ABC)  # the ABC caches up the hierarchy were cleared
    kt.uninstall()  # not installed: nothing happens
    assert snapshot() == before


def test_classes_registered_by_others_stay_registered():
    base = physics.PhysicsModelBase

    class Theirs:
        def step(self, state, action, interval=None):
            return state

        def verify_state(self, state, last_state, interval=None):
            return True

    before = kt._abc_registry(base)
    base.register(Theirs)
    try:
        with kt.installed():
            assert issubclass(Theirs, base) and issubclass(k.SingleTrackDrift, base)
        assert issubclass(Theirs, base) and not issubclass(k.SingleTrackDrift, base)
    finally:
        base._abc_registry_clear()
        for cls in before:
            base.register(cls)
        base._abc_caches_clear()
    assert kt._abc_registry(base) == before


def test_context_manager_nests_and_leaves_an_earlier_install_alone():
    with kt.installed():
        with kt.installed():
            assert physics.PointMass is k.PointMass
        assert kt.is_installed() and physics.PointMass is k.PointMass
    assert not kt.is_installed() and physics.PointMass is not k.PointMass
    kt.install()
    with kt.installed():
        pass
    assert kt.is_installed() and physics.PointMass is k.PointMass
    kt.uninstall()
    with pytest.raises(RuntimeError), kt.installed():
        raise RuntimeError("the block fails")
    assert not kt.is_installed() and physics.PointMass is not k.PointMass
