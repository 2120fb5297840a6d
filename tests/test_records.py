"""The light record classes behave as the dataclasses they replace."""

import pytest

from glslx.records import FrozenInstanceError, field, fields, record


@record(frozen=True, slots=True, order=True)
class Version:
    number: int
    profile: str = ""


@record(eq=False)
class Symbol:
    name: str
    uses: list = field(default_factory=list)
    hidden: int = field(default=0, repr=False)


@record(frozen=True, slots=True, kw_only=True)
class Row:
    signature: str
    since: int = 110


@record
class Base:
    x: int


@record
class Derived(Base):
    y: int = 2

    def __post_init__(self):
        self.total = self.x + self.y


def test_frozen_records_compare_hash_and_order_by_fields():
    assert Version(110) == Version(110, "")
    assert hash(Version(100, "es")) == hash(Version(100, "es"))
    assert sorted([Version(330, "core"), Version(110)]) == [Version(110), Version(330, "core")]
    assert Version(110) != Version(110, "es")


def test_frozen_records_refuse_assignment():
    with pytest.raises(FrozenInstanceError):
        Version(110).number = 120


def test_defaults_and_factories_are_fresh_per_instance():
    a, b = Symbol("a"), Symbol("b")
    a.uses.append(1)
    assert b.uses == [] and a.hidden == 0


def test_eq_false_keeps_identity_semantics():
    a, b = Symbol("x"), Symbol("x")
    assert a != b and len({a, b}) == 2


def test_repr_leaves_out_repr_false_fields():
    assert repr(Symbol("x")) == "Symbol(name='x', uses=[])"


def test_keyword_only_fields_must_be_named():
    assert Row(signature="vec4 f()").since == 110
    with pytest.raises(TypeError):
        Row("vec4 f()")


def test_inherited_fields_come_first_and_post_init_runs():
    value = Derived(1)
    assert (value.x, value.y, value.total) == (1, 2, 3)
    assert [f.name for f in fields(Derived)] == ["x", "y"]


def test_mutable_records_with_eq_are_unhashable_like_dataclasses():
    with pytest.raises(TypeError):
        hash(Base(1))


def test_slotted_records_have_no_instance_dict():
    assert not hasattr(Version(110), "__dict__")


def test_frozen_records_with_and_without_slots_survive_pickle():
    """The check cache and worker processes pickle reports: frozen records
    (Span, Label: slots) and plain ones (SourceFile) come back equal."""
    import pickle

    from glslx.diagnostics import Label
    from glslx.source import SourceFile, Span

    source = SourceFile("a.frag", "void main() {}\n")
    label = Label(Span(1, 4), "here", source)
    again = pickle.loads(pickle.dumps(label))
    assert again.span == Span(1, 4) and again.message == "here" and again.source.text == source.text
    assert vars(pickle.loads(pickle.dumps(source)))["path"] == "a.frag"


def test_replace_copies_with_changed_fields_and_refuses_unknown_ones():
    from glslx.records import replace

    derived = Derived(1, 5)
    copy = replace(derived, y=7)
    assert (copy.x, copy.y, copy.total) == (1, 7, 8) and derived.y == 5
    assert replace(Row(signature="f"), since=120) == Row(signature="f", since=120)
    with pytest.raises(TypeError, match="no field 'z'"):
        replace(derived, z=1)


def test_record_classes_are_defined_one_way():
    from pathlib import Path

    import glslx

    root = Path(glslx.__file__).parent
    using = {path.relative_to(root).as_posix() for path in root.rglob("*.py")
             if "from dataclasses import" in path.read_text(encoding="utf-8")
             or "import dataclasses" in path.read_text(encoding="utf-8")}
    assert not using, f"define these classes with glslx.records: {sorted(using)}"


def test_a_frozen_slotted_record_sets_its_fields_through_the_slots_and_stays_frozen():
    from glslx.records import FrozenInstanceError, record

    @record(frozen=True, slots=True)
    class Base:
        a: int

    @record(frozen=True, slots=True)
    class Derived(Base):
        b: int = 2

    value = Derived(1)
    assert (value.a, value.b) == (1, 2) and value == Derived(1, 2) and hash(value) == hash(Derived(1, 2))
    with pytest.raises(FrozenInstanceError):
        value.a = 3
    assert "_setattr" not in Derived.__init__.__code__.co_names  # each field through its slot's descriptor
