"""Macro definitions and expansion.

GLSL 1.10 §3.3: "#define and #undef functionality are defined as is standard
for C++ preprocessors for macro definitions both with and without macro
parameters."  Expansion follows C: arguments are fully macro-expanded before
substitution (unless next to ``##``), the result is rescanned together with
the rest of the text, and a macro is not expanded again inside its own
expansion (each token carries the set of macro names that may not expand
it).  A function-like macro name not followed by ``(`` is not expanded.

GLSL has no stringification (a ``#`` in a macro body is rejected when the
macro is defined); ``##`` token pasting is supported as in C.
"""

from __future__ import annotations

from ..records import field, record
from ..source import Expansion, Span
from .pp_lexer import SINGLE_TOKEN, TOKEN, Tok


class LimitExceeded(Exception):
    """A resource limit was hit; the preprocessor stops."""

    def __init__(self, code: str, message: str, span: Span):
        super().__init__(message)
        self.code = code
        self.message = message
        self.span = span


@record
class Macro:
    """A macro: ``params`` is None for object-like macros.

    ``dynamic`` names a predefined macro whose value depends on where it is
    used (``line`` for ``__LINE__``, ``file`` for ``__FILE__``).
    """

    name: str
    params: tuple[str, ...] | None
    body: list[Tok]
    definition: Span | None
    predefined: bool = False
    dynamic: str | None = None
    param_index: dict[str, int] = field(default_factory=dict)
    #: identifiers of the body (to see whether rescanning can expand anything)
    body_ids: tuple[str, ...] = ()
    #: the replacement as text, for object-like macros without ``##``
    plain_text: str | None = None

    def __post_init__(self) -> None:
        if self.params:
            self.param_index = {p: i for i, p in enumerate(self.params)}
        self.body_ids = tuple(t.text for t in self.body if t.kind == "id")
        if self.params is None and self.dynamic is None and not any(t.kind == "paste" for t in self.body):
            self.plain_text = " ".join(t.text for t in self.body)

    def same_definition(self, other: "Macro") -> bool:
        """C's rule for benign redefinition: same parameters and the same
        replacement list, with white space between tokens compared only for
        presence."""
        if self.params != other.params or len(self.body) != len(other.body):
            return False
        for i, (a, b) in enumerate(zip(self.body, other.body)):
            if a.text != b.text or (i and a.space != b.space):
                return False
        return True


class Expander:
    """Expands macros in token lists, optionally reading further tokens
    (arguments of a function-like macro) from the text after them."""

    def __init__(self, pp: "object"):
        # ``pp`` is the driver: it provides macros, limits, text access,
        # span conversion and diagnostics.
        self.pp = pp
        self.macros: dict[str, Macro] = pp.macros
        self.limits = pp.limits
        self.produced = 0
        self.arg_depth = 0
        self.text_pos: int | None = None
        self.text_start = 0

    # -- reading -----------------------------------------------------------

    def _text_token(self, consume: bool) -> Tok | None:
        """Next significant token of the text at ``text_pos`` (crossing
        newlines and comments), or None at the end or at a directive line."""
        pos = self.text_pos
        if pos is None:
            return None
        text = self.pp.text
        match = TOKEN.match
        space = False
        after_newline = False
        while True:
            m = match(text, pos)
            if m is None:
                return None
            kind = m.lastgroup
            if kind == "ws" or kind == "lc":
                space = True
                pos = m.end()
                continue
            if kind == "nl":
                space = after_newline = True
                pos = m.end()
                continue
            if kind == "bc":
                close = text.find("*/", m.end())
                if close < 0:
                    return None
                space = True
                pos = close + 2
                continue
            if after_newline and text[m.start()] == "#":
                return None
            if kind == "bad":
                if not consume:
                    return None
                self.pp.report_bad_characters(m.start(), m.end())
                pos = m.end()
                continue
            tok = Tok(kind, m.group(), m.start(), m.end(), space)
            if consume:
                self.text_pos = m.end()
            return tok

    # -- expansion ---------------------------------------------------------

    def expand_tokens(self, tokens: list[Tok]) -> list[Tok]:
        """Fully expand a free-standing token list (no text after it)."""
        saved = self.text_pos
        self.text_pos = None
        try:
            return self._expand(list(reversed(tokens)))
        finally:
            self.text_pos = saved

    def expand_from_text(self, name: Tok, after: int) -> tuple[list[Tok], int] | None:
        """Expand the macro invocation starting with ``name`` in the text;
        returns the output tokens and the text offset after the invocation,
        or None when ``name`` is a function-like macro not followed by ``(``."""
        macro = self.macros[name.text]
        self.text_pos = after
        self.text_start = name.start
        if macro.params is not None:
            nxt = self._text_token(consume=False)
            if nxt is None or nxt.text != "(":
                self.text_pos = None
                return None
        try:
            out = self._expand([name])
            return out, self.text_pos
        finally:
            self.text_pos = None

    def _expand(self, pending: list[Tok]) -> list[Tok]:
        out: list[Tok] = []
        macros = self.macros
        while pending:
            tok = pending.pop()
            if tok.kind != "id":
                out.append(tok)
                continue
            macro = macros.get(tok.text)
            if macro is None or tok.text in tok.hide:
                out.append(tok)
                continue
            if macro.params is None:
                exp = self._expansion(macro, tok, tok.end)
                result = self._object_body(macro, tok, exp)
                if result is None:
                    result = self._substitute(macro, None, tok.hide | {macro.name}, exp, tok.space, tok.depth + 1)
            else:
                if pending:
                    nxt = pending[-1]
                    is_call = nxt.text == "("
                else:
                    nxt = self._text_token(consume=False)
                    is_call = nxt is not None and nxt.text == "("
                if not is_call:
                    out.append(tok)
                    continue
                self._take(pending)  # the "("
                collected = self._collect_args(pending, tok)
                if collected is None:
                    continue
                args, close = collected
                if not self._check_arg_count(macro, tok, args, close):
                    continue
                exp = self._expansion(macro, tok, close.end if close.exp is None and tok.exp is None else tok.end)
                expanded = [self._expand_argument(a, tok) for a in args]
                hide = (tok.hide & close.hide) | {macro.name}
                result = self._substitute(macro, (args, expanded), hide, exp, tok.space, tok.depth + 1)
            self.produced += len(result)
            if self.produced > self.limits.max_expansion_tokens:
                self._too_much(tok)
            pending.extend(reversed(result))
        return out

    def _too_much(self, tok: Tok) -> None:
        raise LimitExceeded(
            "P071",
            f"macro expansion handled more than {self.limits.max_expansion_tokens} tokens",
            self._root_span(tok),
        )

    def _take(self, pending: list[Tok]) -> Tok | None:
        if pending:
            return pending.pop()
        return self._text_token(consume=True)

    def _collect_args(self, pending: list[Tok], name: Tok) -> tuple[list[list[Tok]], Tok] | None:
        args: list[list[Tok]] = [[]]
        depth = 0
        budget = self.limits.max_expansion_tokens
        while True:
            self.produced += 1
            if self.produced > budget:
                self._too_much(name)
            tok = self._take(pending)
            if tok is None:
                self.pp.error(
                    "P019",
                    self._root_span(name),
                    f"unterminated argument list invoking macro `{name.text}`",
                    help="close the argument list with `)` before the end of the file or the next directive",
                )
                return None
            text = tok.text
            if text == "(":
                depth += 1
            elif text == ")":
                if depth == 0:
                    return args, tok
                depth -= 1
            elif text == "," and depth == 0:
                if len(args) > self.limits.max_macro_params:
                    continue
                args.append([])
                continue
            args[-1].append(tok)

    def _check_arg_count(self, macro: Macro, name: Tok, args: list[list[Tok]], close: Tok) -> bool:
        expected = len(macro.params)
        got = len(args)
        if expected == 0 and got == 1 and not args[0]:
            args.clear()
            return True
        if got == expected:
            return True
        self.pp.error(
            "P018",
            self._root_span(name, close),
            f"macro `{macro.name}` takes {expected} argument{'s' if expected != 1 else ''}, {got} given",
            help=f"pass exactly {expected} argument{'s' if expected != 1 else ''} separated by commas",
        )
        return False

    def _expand_argument(self, arg: list[Tok], name: Tok) -> list[Tok]:
        if not any(t.kind == "id" and t.text in self.macros for t in arg):
            return arg
        if self.arg_depth >= self.limits.max_expansion_depth:
            raise LimitExceeded(
                "P070",
                f"macro arguments nest deeper than {self.limits.max_expansion_depth}",
                self._root_span(name),
            )
        self.arg_depth += 1
        saved = self.text_pos
        self.text_pos = None
        try:
            return self._expand(list(reversed(arg)))
        finally:
            self.text_pos = saved
            self.arg_depth -= 1

    def _object_body(self, macro: Macro, tok: Tok, exp: Expansion) -> list[Tok] | None:
        """Body of a predefined macro whose value depends on the use site."""
        if macro.dynamic is None:
            return None
        if macro.dynamic == "line":
            value = self.pp.presumed_line(self._root_offset(tok))
        else:
            value = self.pp.source_string
        return [Tok("num", str(value), tok.start, tok.end, tok.space, tok.hide | {macro.name}, exp, tok.depth + 1)]

    def _substitute(self, macro: Macro, args, hide: frozenset, exp: Expansion, space: bool, depth: int) -> list[Tok]:
        body = macro.body
        out: list[Tok] = []
        index = macro.param_index
        pasting = False
        n = len(body)
        for i, bt in enumerate(body):
            first_space = space if i == 0 else bt.space
            if args is not None and bt.kind == "id" and bt.text in index:
                raw, expanded = args
                k = index[bt.text]
                pasted = (i > 0 and body[i - 1].kind == "paste") or (i + 1 < n and body[i + 1].kind == "paste")
                source = raw[k] if pasted else expanded[k]
                if not source and pasted:
                    out.append(Tok("placemarker", "", bt.start, bt.end, first_space, hide, exp))
                for j, a in enumerate(source):
                    if a.exp is None:
                        out.append(a.copy(a.hide | hide, exp, first_space if j == 0 else None, depth))
                    else:
                        out.append(a.copy(a.hide | hide, a.exp, first_space if j == 0 else None, a.depth))
                continue
            if bt.kind == "paste":
                pasting = True
            out.append(bt.copy(hide, exp, first_space, depth))
        if pasting:
            out = self._paste(out, macro)
        return out

    def _paste(self, tokens: list[Tok], macro: Macro) -> list[Tok]:
        out: list[Tok] = []
        i = 0
        n = len(tokens)
        while i < n:
            tok = tokens[i]
            if tok.kind == "paste" and out and i + 1 < n:
                left = out.pop()
                right = tokens[i + 1]
                i += 2
                if left.kind == "placemarker":
                    out.append(right)
                    continue
                if right.kind == "placemarker":
                    out.append(left)
                    continue
                joined = left.text + right.text
                if SINGLE_TOKEN.match(joined):
                    m = TOKEN.match(joined)
                    out.append(Tok(m.lastgroup, joined, left.start, right.end, left.space, left.hide, left.exp, left.depth))
                else:
                    self.pp.error(
                        "P020",
                        self._root_span(left),
                        f"pasting `{left.text}` and `{right.text}` in macro `{macro.name}` does not give a valid token",
                        help="`##` must join two pieces into a single identifier, number or operator",
                    )
                    out.append(left)
                    out.append(right)
                continue
            out.append(tok)
            i += 1
        return [t for t in out if t.kind != "placemarker"]

    # -- provenance --------------------------------------------------------

    def _root_offset(self, tok: Tok) -> int:
        """Original offset of the outermost invocation that produced ``tok``."""
        exp = tok.exp
        if exp is None:
            return self.pp.orig(tok.start)
        while exp.parent is not None:
            exp = exp.parent
        return exp.invocation.start

    def _root_span(self, tok: Tok, last: Tok | None = None) -> Span:
        exp = tok.exp
        if exp is None:
            end = last.end if last is not None and last.exp is None else tok.end
            return self.pp.span(tok.start, end)
        while exp.parent is not None:
            exp = exp.parent
        return Span(exp.invocation.start, exp.invocation.end)

    def _expansion(self, macro: Macro, tok: Tok, end: int) -> Expansion:
        if tok.depth >= self.limits.max_expansion_depth:
            raise LimitExceeded(
                "P070",
                f"macro expansions nest deeper than {self.limits.max_expansion_depth}",
                self._root_span(tok),
            )
        return Expansion(macro.name, macro.definition, self.pp.span(tok.start, max(end, tok.end)), tok.exp)

