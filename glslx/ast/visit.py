"""Walking the AST: child iteration, an iterative walk, and a visitor base.

:func:`iter_children` yields a node's direct children in field order;
:func:`walk` visits a whole tree without recursion (trees can be deep:
``a + a + ... + a`` nests one :class:`~glslx.ast.nodes.BinaryOp` per
operator).  :class:`NodeVisitor` dispatches to ``visit_<ClassName>`` like
pycparser's ``NodeVisitor``; its :meth:`~NodeVisitor.generic_visit` recurses,
so prefer :func:`walk` for whole-tree scans of untrusted input.
"""

from __future__ import annotations

from typing import Callable, Iterator

from .nodes import Node

_CHILD_FIELDS: dict[type, tuple[str, ...]] = {}


def child_fields(cls: type) -> tuple[str, ...]:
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
    """Every node of the tree rooted at ``node``, in pre-order, iteratively."""
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        children = list(iter_children(current))
        children.reverse()
        stack.extend(children)


class NodeVisitor:
    """Calls ``visit_<ClassName>(node)``, or :meth:`generic_visit` when the
    subclass has no such method."""

    def __init__(self) -> None:
        self._methods: dict[type, Callable[[Node], object]] = {}

    def visit(self, node: Node):
        cls = type(node)
        method = self._methods.get(cls) if hasattr(self, "_methods") else None
        if method is None:
            method = getattr(self, "visit_" + cls.__name__, self.generic_visit)
            if hasattr(self, "_methods"):
                self._methods[cls] = method
        return method(node)

    def generic_visit(self, node: Node) -> None:
        for child in iter_children(node):
            self.visit(child)
