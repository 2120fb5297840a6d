"""Walking the AST: child iteration, an iterative walk, and a visitor base.

:func:`iter_children` yields a node's direct children in field order;
:func:`walk` visits a whole tree without recursion (trees can be deep:
``a + a + ... + a`` nests one :class:`~glslx.ast.nodes.BinaryOp` per
operator).  :class:`NodeVisitor` dispatches to ``visit_<ClassName>`` like
pycparser's ``NodeVisitor``; its :meth:`~NodeVisitor.generic_visit` recurses,
so prefer :func:`walk` for whole-tree scans of untrusted input.

:func:`method_for` is the one dispatch of glslx's tree walks: the method
``<prefix><ClassName>`` of a walker class for a node class, looked up once.
The visitor uses it with ``visit_``, the semantic checker with ``expr_`` and
``stmt_``, the printer with ``visit_``.
"""

from __future__ import annotations

from .nodes import FieldAccess, Index, Node

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Callable, Iterator

_CHILD_FIELDS: dict[type, tuple[str, ...]] = {}

#: (walker class, node class, prefix) -> the unbound method, or None
_METHODS: dict[tuple[type, type, str], Callable | None] = {}


def method_for(walker: type, node_class: type, prefix: str) -> Callable | None:
    """The unbound method ``<prefix><node class name>`` of ``walker`` (None
    when it has none), looked up once per (walker, node class, prefix)."""
    key = (walker, node_class, prefix)
    try:
        return _METHODS[key]
    except KeyError:
        method = _METHODS[key] = getattr(walker, prefix + node_class.__name__, None)
        return method


def selected_from(node: Node) -> Node:
    """What ``a[0].x`` and ``s.b`` select from: ``node`` down through member
    selections and indexing (the variable, or a call's result)."""
    while isinstance(node, (FieldAccess, Index)):
        node = node.base
    return node


def child_fields(cls: type[Node]) -> tuple[str, ...]:
    """Names of the fields of ``cls`` that may hold nodes (all but spans)."""
    names = _CHILD_FIELDS.get(cls)
    if names is None:
        names = tuple(name for name in cls._fields if not name.endswith("span"))
        _CHILD_FIELDS[cls] = names
    return names


def iter_children(node: Node) -> Iterator[Node]:
    """The direct children of ``node``, in field order (lists flattened)."""
    for name in child_fields(type(node)):
        value = getattr(node, name)
        if isinstance(value, Node):
            yield value
        elif isinstance(value, list):
            for item in value:
                if isinstance(item, Node):
                    yield item


def walk(node: Node) -> Iterator[Node]:
    """Every node of the tree rooted at ``node``, in pre-order, iteratively.

    (:func:`iter_children` inlined: the walk runs once per node of every
    tree the linker and the rules scan.)"""
    stack = [node]
    pop = stack.pop
    push = stack.append
    known = _CHILD_FIELDS
    while stack:
        current = pop()
        yield current
        cls = type(current)
        names = known.get(cls)
        if names is None:
            names = child_fields(cls)
        children: list[Node] = []
        for name in names:
            value = getattr(current, name)
            if isinstance(value, Node):
                children.append(value)
            elif isinstance(value, list):
                for item in value:
                    if isinstance(item, Node):
                        children.append(item)
        if len(children) == 1:
            push(children[0])
        elif children:
            children.reverse()
            stack.extend(children)


class NodeVisitor:
    """Calls ``visit_<ClassName>(node)``, or :meth:`generic_visit` when the
    subclass has no such method."""

    def visit(self, node: Node):
        method = method_for(type(self), type(node), "visit_")
        if method is None:
            return self.generic_visit(node)
        return method(self, node)

    def generic_visit(self, node: Node) -> None:
        for child in iter_children(node):
            self.visit(child)
