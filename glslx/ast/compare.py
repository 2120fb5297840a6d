"""Structural comparison and text dumps of ASTs, ignoring spans.

Both work iteratively, so trees of any depth are fine.
"""

from __future__ import annotations

from .nodes import Node
from .visit import child_fields


def structurally_equal(a: Node, b: Node) -> bool:
    """True when ``a`` and ``b`` have the same node classes and field values,
    spans aside."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        if isinstance(x, Node) or isinstance(y, Node):
            if type(x) is not type(y):
                return False
            for name in child_fields(type(x)):
                stack.append((getattr(x, name), getattr(y, name)))
        elif isinstance(x, list) or isinstance(y, list):
            if not (isinstance(x, list) and isinstance(y, list)) or len(x) != len(y):
                return False
            stack.extend(zip(x, y))
        elif type(x) is not type(y) or x != y:
            return False
    return True


def _scalar(value) -> bool:
    return not isinstance(value, (Node, list))


def dump(node: Node, indent: str = "  ") -> str:
    """An indented, span-free rendering of the tree, one node per line::

        BinaryOp op='+'
          left: Identifier name='a'
          right: IntLiteral value=1 unsigned=False text='1'
    """
    lines: list[str] = []
    stack: list[tuple[int, str, object]] = [(0, "", node)]
    while stack:
        depth, label, value = stack.pop()
        prefix = indent * depth + (f"{label}: " if label else "")
        if not isinstance(value, Node):
            lines.append(prefix + repr(value))
            continue
        names = child_fields(type(value))
        scalars = " ".join(f"{n}={getattr(value, n)!r}" for n in names if _scalar(getattr(value, n)))
        lines.append(prefix + type(value).__name__ + (" " + scalars if scalars else ""))
        pending: list[tuple[int, str, object]] = []
        for name in names:
            field_value = getattr(value, name)
            if isinstance(field_value, Node):
                pending.append((depth + 1, name, field_value))
            elif isinstance(field_value, list):
                if not field_value:
                    pending.append((depth + 1, name, []))
                for i, item in enumerate(field_value):
                    pending.append((depth + 1, f"{name}[{i}]", item))
        pending.reverse()
        stack.extend(pending)
    return "\n".join(lines)
