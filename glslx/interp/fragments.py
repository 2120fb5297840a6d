"""The fragment side of a draw: rasterization, early depth test, attribute
interpolation, the fragment stage and the framebuffer writes.

* fragments come from the triangles' spans (:func:`~.spans.row_spans`);
  depth and the perspective weights from their planes
  (:func:`~.spans.interpolation_planes`), evaluated the same way on every
  route, so a fragment's depth does not depend on how it was produced;
* with the depth test on and a fragment stage that neither discards nor
  writes gl_FragDepth, the fragments the test keeps are known before
  shading (shading has no other effect), so only those are shaded (with
  their quads' helper pixels when the stage takes derivatives); otherwise
  every fragment is shaded and the test runs after;
* §3.5.1: attributes are interpolated "a = (Σ f_i a_i / w_i) / (Σ f_i /
  w_i)"; here as a_0 + W_1 (a_1 - a_0) + W_2 (a_2 - a_0) with the
  perspective-correct weights W_i, so an attribute equal at the corners is
  exactly that value everywhere;
* §4.1.5 depth test ``LESS`` ("passes if the incoming z value is less than
  the stored z value"), fragments of one draw in order; §4.1.6 / §4.3
  colour writes to an RGBA8 buffer, clamped and quantised.

Per-fragment values are kept component-major (a (k, n) block, handed to the
fragment stage as (n, k) views): numpy then runs every component operation
over the long invocation axis, also where a scalar or a constant takes part.
"""

from __future__ import annotations

import numpy as np

from .spans import Spans, interpolation_planes, per_point, row_spans

_DERIVATIVE_FUNCTIONS = ("dFdx", "dFdy", "fwidth")


def fragment_traits(program) -> tuple[bool, bool]:
    """(may discard, may need derivatives) of the fragment stage: a
    ``discard`` anywhere, and a call of a derivative or texture function
    (implicit LOD comes from derivatives) anywhere in its shaders."""
    traits = getattr(program, "_fragment_traits", None)
    if traits is None:
        from ..ast import nodes as ast
        from ..ast.visit import walk

        discard = derivatives = False
        for fe in program.fragment_shaders:
            discard = discard or any(isinstance(node, ast.DiscardStatement) for node in walk(fe.unit))
            for callee in fe.analysis.callee_of.values():
                name = getattr(callee, "name", "") or ""
                if name in _DERIVATIVE_FUNCTIONS or name.startswith(("texture", "shadow")):
                    derivatives = True
        traits = (discard, derivatives)
        program._fragment_traits = traits
    return traits


def colour_levels(rgba) -> np.ndarray:
    """The 8-bit levels (uint8) an RGBA8 buffer stores for colours:
    round-half-even(clamp(c, 0, 1) * 255), exact in float64; NaN stores 0."""
    return _levels(np.asarray(rgba)).astype(np.uint8)


def _levels(c: np.ndarray) -> np.ndarray:
    """:func:`colour_levels` as float64 whole numbers, same layout."""
    c = np.fmax(c, 0.0)  # a new array; NaN -> 0
    np.minimum(c, 1.0, out=c)
    c = c.astype(np.float64, copy=False)
    c *= 255.0
    np.rint(c, out=c)
    return c


def quantise(rgba) -> np.ndarray:
    """A colour as an RGBA8 buffer stores it (clamped, 8 bits per channel), as k / 255."""
    return colour_levels(rgba) / 255.0


def stored_colour(rgba, dtype) -> np.ndarray:
    """What a colour buffer of ``dtype`` holds for ``rgba``: the levels (uint8) or k / 255."""
    levels = colour_levels(rgba)
    if dtype == np.uint8:
        return levels
    return np.divide(levels, 255.0, dtype=dtype)


def store_colours(fb, pid: np.ndarray, rgba: np.ndarray) -> None:
    """Write (m, 4) colours ``rgba`` to the flat pixels ``pid`` of ``fb``'s
    colour buffer, as the buffer stores them."""
    levels = _levels(rgba.T)  # (4, m): one pass per channel
    color = fb.color
    if fb.levels and color.flags.c_contiguous:
        # A pixel's four bytes as one little-endian word: R + 256 G + 65536 B + 2^24 A.
        word = levels[3] * 256.0
        for channel in (2, 1, 0):
            word += levels[channel]
            if channel:
                word *= 256.0
        color.reshape(-1).view("<u4")[pid] = word.astype("<u4")
        return
    if fb.levels:
        stored = levels.T.astype(np.uint8, order="C")
    else:
        stored = np.divide(levels.T, 255.0).astype(color.dtype, order="C", copy=False)
    if color.flags.c_contiguous:
        pixel = np.dtype((np.void, 4 * stored.itemsize))  # numpy copies whole pixels
        np.put(color.reshape(-1).view(pixel), pid, stored.view(pixel).reshape(-1))
    else:
        color[np.divmod(pid, fb.width)] = stored


def depth_winners(pid: np.ndarray, depth: np.ndarray, stored: np.ndarray) -> np.ndarray:
    """Which of the fragments (in draw order; at most one per pixel per
    triangle) are left in the framebuffer by the sequential ``LESS`` depth
    test: per pixel the first fragment of least depth, if that is less than
    the stored depth.  ``stored`` is the flat depth buffer."""
    best = stored.copy()
    np.fmin.at(best, pid, depth)
    improved = best < stored
    best[~improved] = np.nan  # no fragment equals it
    won = depth == np.take(best, pid)
    # Every pixel whose depth improves has a winner; more winners than such pixels are ties.
    if np.count_nonzero(won) != np.count_nonzero(improved):  # equal depths: the first
        picked = pid[won]
        seq = np.nonzero(won)[0]
        first = np.full(stored.size, depth.size, np.int64)
        np.minimum.at(first, picked, seq)
        won[seq[first[picked] != seq]] = False
    return won


def last_writers(pid: np.ndarray, size: int) -> np.ndarray:
    """Without the depth test: per pixel the last fragment in draw order."""
    last = np.full(size, -1, np.int64)
    seq = np.arange(pid.size)
    np.maximum.at(last, pid, seq)
    return last[pid] == seq


def quads_of(tris, tri, x, y, width, height, owner=None):
    """Every 2x2 quad (of its triangle) holding one of the fragments given,
    whole, in quad order (x, y), (x+1, y), (x, y+1), (x+1, y+1), triangle
    by triangle: (tri, x, y, covered).  ``covered``: inside the triangle
    and the window, or, with ``owner`` (flat pixel -> triangle), the pixels
    whose owner is the quad's triangle."""
    qw, qh = (width + 2) // 2, (height + 2) // 2
    keys = np.unique((tri * qh + (y >> 1)) * qw + (x >> 1))
    qtri, rest = np.divmod(keys, qw * qh)
    qy, qx = np.divmod(rest, qw)
    tri4 = np.repeat(qtri, 4)
    x4 = (qx[:, None] * 2 + np.array([0, 1, 0, 1])).reshape(-1)
    y4 = (qy[:, None] * 2 + np.array([0, 0, 1, 1])).reshape(-1)
    on_screen = (x4 < width) & (y4 < height)
    if owner is None:
        covered = tris.inside(tri4, tris.edges(tri4, x4 + 0.5, y4 + 0.5)) & on_screen
    else:
        pid = np.where(on_screen, y4 * width + x4, 0)
        covered = on_screen & (owner[pid] == tri4)
    return tri4, x4, y4, covered


def needed_columns(layout, two_side: bool) -> np.ndarray:
    """The interpolated columns the fragment stage gets (back colours only with two-sided colour)."""
    columns, offset = [], 0
    for _name, shape, is_colour in layout:
        width = int(np.prod(shape))
        columns.extend(range(offset, offset + width))
        offset += width
        if is_colour:
            if two_side:
                columns.extend(range(offset, offset + width))
            offset += width
    return np.array(columns, np.int64)


def constant_columns(attrs, needed) -> np.ndarray:
    """(K,) bool: which ``needed`` columns of (T, 3, C) ``attrs`` are equal,
    bit for bit (-0.0 is not 0.0), at every corner."""
    if needed.size == 0 or attrs.shape[0] == 0:
        return np.ones(needed.size, bool)
    bits = np.ascontiguousarray(attrs[:, :, needed], np.float64).view(np.int64).reshape(-1, needed.size)
    return (bits == bits[:1]).all(axis=0)


def interpolate(attrs, tris, tri, weights, needed, fd, constant=None) -> np.ndarray:
    """(K, n) the ``needed`` attribute columns of (T, 3, C) ``attrs`` (caller's
    corner order) at n fragments of triangles ``tri`` (non-decreasing) with
    perspective-correct weights (2, n) of counter-clockwise corners 1 and 2.
    A column equal at every corner of the draw (``constant``, by default
    :func:`constant_columns` of ``attrs``) is that value at every fragment."""
    if constant is None:
        constant = constant_columns(attrs, needed)
    every = needed.size == attrs.shape[2] and (needed == np.arange(needed.size)).all()
    per_tri = attrs if every else attrs[:, :, needed]
    per_tri = np.where(tris.swapped[:, None, None], per_tri[:, [0, 2, 1]], per_tri)
    out = np.empty((needed.size, tri.size), fd)
    for k in np.nonzero(constant)[0]:
        out[k] = per_tri[0, 0, k]
    varying = np.nonzero(~constant)[0]
    if varying.size == 0:
        return out
    counts = np.diff(np.searchsorted(tri, np.arange(per_tri.shape[0] + 1)))  # tri is sorted
    per_tri = per_tri[:, :, varying]

    def spread(values):  # (T, k) float64 -> (k, n) in the program's float type
        return np.repeat(np.ascontiguousarray(values.T, dtype=fd), counts, axis=1)

    contiguous = varying[-1] - varying[0] + 1 == varying.size
    block = out[varying[0]:varying[-1] + 1] if contiguous else np.empty((varying.size, tri.size), fd)
    np.multiply(spread(per_tri[:, 1] - per_tri[:, 0]), weights[0], out=block)
    block += spread(per_tri[:, 0])
    term = spread(per_tri[:, 2] - per_tri[:, 0])
    term *= weights[1]
    block += term
    if not contiguous:
        out[varying] = block
    return out


def _fragment_inputs(program, state, layout, attrs, tris, tri, u, inv_w, front, fglobals, needed, constant):
    """The interpolated inputs of the fragment stage into ``fglobals`` (``u``:
    the perspective numerators of corners 1 and 2, ``inv_w`` their sum over
    the three corners; ``needed`` the columns the stage gets, ``constant``
    those equal over the whole draw)."""
    if not needed.size:
        return
    n = tri.size
    fd = program.float_dtype
    weights = np.empty((2, n), fd)
    with np.errstate(all="ignore"):
        scale = 1 / np.where(inv_w == 0, 1, inv_w)
        for corner in (0, 1):  # computed in float64, stored in the program's float type
            np.multiply(u[corner], scale, out=weights[corner], casting="same_kind")
    packed = interpolate(attrs, tris, tri, weights, needed, fd, constant)
    row = 0
    for name, shape, is_colour in layout:
        width_k = int(np.prod(shape))
        block = packed[row:row + width_k]  # (k, n): component-major
        row += width_k
        if is_colour:
            value = block.T
            if state.two_side:
                back = packed[row:row + width_k].T
                row += width_k
                value = np.where(front[:, None], value, back)
            fglobals[name] = value
        elif shape == ():
            fglobals[name] = block[0]
        else:
            fglobals[name] = block.T.reshape((n,) + tuple(shape))


#: Fragments rasterized and shaded at once.  A draw with more is cut into
#: batches: bands of whole rows (even-aligned, so 2x2 quads stay whole) of
#: at most this many pixels, each band in draw order, cut again between
#: triangles where it holds more; a pixel's fragments keep their order, so
#: the depth test and the writes give what one pass gives, in bounded memory.
FRAGMENTS_AT_ONCE = 1 << 18


def rasterize_shade_write(program, fb, state, tris, attrs, front_of, layout, textures):
    """Rasterize all triangles of a draw (``tris``: :class:`~.raster.Triangles`,
    ``attrs`` (T, 3, C) their vertex outputs, ``front_of`` (T,) their facing),
    run the fragment stage for the fragments that matter and write the
    framebuffer, batch by batch (:data:`FRAGMENTS_AT_ONCE`)."""
    spans = row_spans(tris, fb.width, fb.height)
    if spans.total == 0:
        return
    needed = needed_columns(layout, state.two_side)
    values = np.take(attrs, needed, axis=2)  # (T, 3, K): what the fragment stage gets, contiguous
    every = np.arange(needed.size)
    constant = constant_columns(values, every)
    for batch in span_batches(spans, fb.width, FRAGMENTS_AT_ONCE):
        _shade_batch(program, fb, state, tris, values, front_of, layout, textures, batch, every, constant)


def span_batches(spans: Spans, width: int, budget: int):
    """The spans cut into batches (:data:`FRAGMENTS_AT_ONCE`); every batch
    triangle-major, with its own ``first``."""
    if spans.total <= budget:
        yield spans
        return
    band_rows = max(2, (budget // width) & ~1)
    order = np.argsort(spans.y // band_rows, kind="stable")
    band = (spans.y // band_rows)[order]
    tri, count = spans.tri[order], spans.count[order]
    before = np.cumsum(count) - count
    band_start = np.r_[True, band[1:] != band[:-1]]
    tri_start = band_start | np.r_[True, tri[1:] != tri[:-1]]
    # Fragments of the band before each span, counted from the band's start.
    base = np.maximum.accumulate(np.where(band_start, before, 0))
    # Each triangle's spans of the band go with its first: cut at triangle starts only.
    owner_start = np.maximum.accumulate(np.where(tri_start, np.arange(order.size), 0))
    group = ((before - base) // budget)[owner_start]
    cut = np.nonzero(band_start | np.r_[True, group[1:] != group[:-1]])[0]
    for a, b in zip(cut, np.r_[cut[1:], order.size]):
        pick = order[a:b]
        c = spans.count[pick]
        yield Spans(spans.tri[pick], spans.y[pick], spans.x0[pick], c, np.cumsum(c) - c,
                    spans.origin_x, spans.origin_y)


def _shade_batch(program, fb, state, all_tris, all_attrs, all_front, layout, textures, spans, needed, constant):
    """One batch of spans: the triangles it touches, their fragments, the
    early depth test, the fragment stage and the writes (``all_attrs``
    (T, 3, C) holds columns ``needed`` of the draw's vertex outputs)."""
    width, height = fb.width, fb.height
    size = width * height
    fd = program.float_dtype
    # Only the triangles with fragments in this batch, numbered 0.. in draw order.
    starts = np.r_[True, spans.tri[1:] != spans.tri[:-1]]
    live = spans.tri[starts]
    if live.size == all_tris.p.shape[0]:  # every triangle of the draw
        tris, attrs, front_of = all_tris, all_attrs, all_front
        origin_x, origin_y = spans.origin_x, spans.origin_y
    else:
        tris = all_tris.subset(live)
        attrs, front_of = np.take(all_attrs, live, axis=0), np.take(all_front, live)
        origin_x, origin_y = spans.origin_x[live], spans.origin_y[live]
    span_tri = np.cumsum(starts) - 1
    planes = interpolation_planes(tris, origin_x, origin_y)
    discard, derivatives = fragment_traits(program)
    writes_depth = "gl_FragDepth" in program.fragment_written
    early = state.depth_test and not discard and not writes_depth
    stored = fb.depth.reshape(-1)  # read only (a copy where the buffer is not contiguous)

    # Every fragment: its span, pixel and depth.
    owner = spans.owners()
    total = spans.total
    count = spans.count
    dx = np.arange(total, dtype=np.float64)
    dx -= np.repeat((spans.first - spans.x0 + origin_x[span_tri]).astype(np.float64), count)
    pid = np.arange(total)
    pid += np.repeat(spans.y * width + spans.x0 - spans.first, count)
    row_values = planes.rows(span_tri, spans.y - origin_y[span_tri])  # (4, R)
    column_step = per_point(planes.per_column, span_tri)  # (4, R)

    def along_rows(k, owner, dx):
        value = np.take(column_step[k], owner)
        value *= dx
        value += np.take(row_values[k], owner)
        return value

    z = np.repeat(column_step[0], count)  # along_rows(0, ...) for every fragment
    z *= dx
    z += np.repeat(row_values[0], count)
    if early:
        won = np.nonzero(depth_winners(pid, z, stored))[0]
        if won.size == 0:
            return
        owner, dx, pid, z = (np.take(a, won) for a in (owner, dx, pid, z))
    tri = np.take(span_tri, owner)
    reads = program.fragment_reads
    covered = None
    if derivatives:
        pixel_owner = None
        if early:
            pixel_owner = np.full(size, -1, np.int64)
            pixel_owner[pid] = tri
        y = np.take(spans.y, owner)
        tri, x, y, covered = quads_of(tris, tri, pid - y * width, y, width, height, pixel_owner)
        pid = y * width + x  # beyond the window for helper pixels off its edge (not written)
        values = planes.at(tri, x - origin_x[tri], y - origin_y[tri])
        z, u, inv_w = values[0], values[1:3], values[3]
    else:
        u = [along_rows(k, owner, dx) for k in (1, 2)]
        inv_w = along_rows(3, owner, dx)
    n = tri.size
    front = np.take(front_of, tri)
    fglobals = program.stage_uniforms(state, n, "fragment")
    _fragment_inputs(program, state, layout, attrs, tris, tri, u, inv_w, front, fglobals, needed, constant)
    if "gl_FragCoord" in reads:
        y, x = np.divmod(pid, width)
        fglobals["gl_FragCoord"] = np.stack([x + 0.5, y + 0.5, z, inv_w]).astype(fd).T
    fglobals["gl_FrontFacing"] = front
    fglobals["gl_PointCoord"] = np.broadcast_to(np.zeros(2, fd), (n, 2))
    fctx = program.fragment.run(n, fglobals, textures=textures, quads=derivatives, is_fragment=True)
    _write(program, fb, state, fctx, n, pid, z, covered, early)


def _write(program, fb, state, fctx, n, pid, z, covered, early):
    """The depth test (unless done before shading) and the colour and depth
    writes of the n shaded fragments (at flat pixels ``pid``)."""
    width, size = fb.width, fb.width * fb.height
    out = fctx.globals
    writes_depth = "gl_FragDepth" in program.fragment_written
    user = getattr(program, "fragment_outputs", ())
    if len(user) == 1 and not {"gl_FragColor", "gl_FragData"} & program.fragment_written and user[0] in out:
        color = np.asarray(out[user[0]], float)
        if color.ndim != 2 or color.shape[1] != 4:
            color = None  # not a vec4 colour: left black, as before
    elif "gl_FragColor" in program.fragment_written or "gl_FragData" not in out:
        color = out.get("gl_FragColor")
    else:
        color = np.asarray(out["gl_FragData"])[:, 0]
    if color is None:
        color = np.zeros((n, 4))
    if writes_depth:
        depth = np.clip(np.broadcast_to(np.asarray(out["gl_FragDepth"], float), (n,)), 0, 1)
    else:
        depth = z
    keep = ~fctx.discarded
    if covered is not None:
        keep &= covered
    if not early:
        stored = fb.depth.reshape(-1)
        idx = np.nonzero(keep)[0]
        won = depth_winners(pid[idx], depth[idx], stored) if state.depth_test else last_writers(pid[idx], size)
        keep = idx[won]
    elif not keep.all():
        keep = np.nonzero(keep)[0]
    else:
        keep = slice(None)
    pid = pid[keep]
    store_colours(fb, pid, np.broadcast_to(np.asarray(color), (n, 4))[keep])
    if state.depth_test:
        if fb.depth.flags.c_contiguous:
            fb.depth.reshape(-1)[pid] = depth[keep]
        else:
            fb.depth[np.divmod(pid, width)] = depth[keep]
