"""libGLU's triangulation of one monotone trim region against its grid (SGI libnurbs,
src/libnurbs/nurbtess: sampleMonoPoly.cc, sampleComp.cc, sampleCompTop.cc,
sampleCompBot.cc, sampleCompRight.cc, monoTriangulation.cc, partitionX.cc, polyDBG.cc,
gridWrap.cc), step for step, so that the fans (their vertices, order and orientation)
and the rectangle blocks are libGLU's.

``sample_mono_poly(loop, u_vals, v_vals, ulinear, vlinear)`` takes the region as its
counter-clockwise list of (u, v) float32 points and the grid's line values and returns
(fans, blocks): the fans as lists of points in libGLU's primStream order (evalStream
draws each as a triangle fan), the blocks as rectBlock's (upper line, lower line, left
inner indices, right inner indices).  Real is float in libnurbs: the arithmetic is float32
in the same order.

Names follow libGLU's functions; a chain is a Python list of points and a range of it
(start, end inclusive) as in vertexArray; a polygon of 2-point directedLines is the list
of its lines' heads in ``next`` order, starting at the line libGLU starts at.
"""
import math

import numpy as np

f32 = np.float32
ZERO = 0.00001                     # sampleMonoPoly.cc
CONCAVITY_ZERO = 1.0e-6            # partitionX.cc


class NotReproduced(Exception):
    """A case libGLU handles with code not ported here (monoPolyPart)."""


# ----------------------------------------------------------------------- primitives
def comp_y(a, b):
    """directedLine.cc compV2InY."""
    if a[1] < b[1]:
        return -1
    if a[1] == b[1] and a[0] < b[0]:
        return -1
    if a[1] == b[1] and a[0] == b[0]:
        return 0
    return 1


def comp_x(a, b):
    """directedLine.cc compV2InX."""
    if a[0] < b[0]:
        return -1
    if a[0] == b[0] and a[1] < b[1]:
        return -1
    if a[0] == b[0] and a[1] == b[1]:
        return 0
    return 1


def area(a, b, c):
    """polyUtil.cc area(), in float."""
    bx, by = f32(b[0] - a[0]), f32(b[1] - a[1])
    cx, cy = f32(c[0] - a[0]), f32(c[1] - a[1])
    return f32(f32(bx * cy) - f32(cx * by))


class Grid:
    """gridWrap: the u and v line values (uniform, accumulated in float)."""

    def __init__(self, u_vals, v_vals):
        self.u, self.v = list(u_vals), list(v_vals)
        self.n_u, self.n_v = len(self.u), len(self.v)
        self.u_min, self.u_max = self.u[0], self.u[-1]
        self.v_min, self.v_max = self.v[0], self.v[-1]

    def fan_with_point(self, v, uleft, uright, vert, out):
        """gridWrap::outputFanWithPoint."""
        if uleft >= uright:
            return
        vv = self.v[v]
        idx = range(uleft, uright + 1) if vert[1] > vv else range(uright, uleft - 1, -1)
        out.append([vert] + [(self.u[i], vv) for i in idx])


class GridChain:
    """gridBoundaryChain: one grid point per v line, lines first, first-1, ..."""

    def __init__(self, grid, first, ulines, inner):
        self.grid, self.first = grid, first
        self.ulines, self.inner = ulines, inner
        self.n = len(ulines)
        self.verts = [(grid.u[ulines[i]], grid.v[first - i]) for i in range(self.n)]

    def v(self, i):
        return self.verts[i][1]

    def u(self, i):
        return self.verts[i][0]

    def vline(self, i):
        return self.first - i

    def inner_u(self, i):
        return self.grid.u[self.inner[i]]

    def lookfor(self, v, i1, i2):
        while i1 < i2 - 1:
            mid = (i1 + i2) // 2
            if v > self.verts[mid][1]:
                i2 = mid
            else:
                i1 = mid
        return i1

    def right_end_fan(self, i, out):
        a, b = self.ulines[i - 1], self.ulines[i]
        g = self.grid.u
        if b > a:
            out.append([self.verts[i - 1]] + [(g[j], self.v(i)) for j in range(a, b + 1)])
        elif b < a:
            out.append([self.verts[i]] + [(g[j], self.v(i - 1)) for j in range(a, b - 1, -1)])

    def left_end_fan(self, i, out):
        a, b = self.ulines[i - 1], self.ulines[i]
        g = self.grid.u
        if b < a:
            out.append([self.verts[i - 1]] + [(g[j], self.v(i)) for j in range(b, a + 1)])
        elif b > a:
            out.append([self.verts[i]] + [(g[j], self.v(i - 1)) for j in range(b, a - 1, -1)])


# --------------------------------------------------------------- vertexArray searches
def below_gen(a, v, s, e):
    """vertexArray::findIndexBelowGen."""
    if s > e or a[e][1] > v:
        return e + 1
    i = e - 1
    while i >= s and not a[i][1] > v:
        i -= 1
    return i + 1


def strict_below_gen(a, v, s, e):
    """vertexArray::findIndexStrictBelowGen."""
    if s > e or a[e][1] >= v:
        return e + 1
    i = e - 1
    while i >= s and not a[i][1] >= v:
        i -= 1
    return i + 1


def first_above_equal_gen(a, v, s, e):
    """vertexArray::findIndexFirstAboveEqualGen."""
    if s > e or a[s][1] < v:
        return s - 1
    i = s
    while i <= e and not a[i][1] <= v:
        i += 1
    if i > e:
        return e
    return i if a[i][1] == v else i - 1


def above_gen(a, v, s, e):
    """vertexArray::findIndexAboveGen."""
    if s > e or a[s][1] < v:
        return s - 1
    i = s + 1
    while i <= e and not a[i][1] < v:
        i += 1
    return i - 1


def skip_equality_from_start(a, v, s, e):
    """vertexArray::skipEqualityFromStart."""
    if a[s][1] != v:
        return s
    i = s + 1
    while i <= e and a[i][1] == v:
        i += 1
    return i - 1


# ------------------------------------------------------------- monoTriangulation.cc
class Reflex:
    """reflexChain: the reflex queue of a monotone chain, fans as vertices make it convex."""

    def __init__(self, increasing):
        self.q, self.inc = [], increasing

    def add(self, v, out):
        """reflexChain::processNewVertex."""
        q = self.q
        if len(q) <= 1:
            q.append(v)
            return
        j = len(q) - 1
        i = j
        while i >= 1:
            if self.inc:
                reflex = area(q[i - 1], q[i], v) <= 0.0
            else:
                reflex = area(v, q[i], q[i - 1]) <= 0.0
            if reflex:
                break
            i -= 1
        if i < j:
            out.append([v] + (q[i:j + 1] if self.inc else q[i:j + 1][::-1]))
        del q[i + 1:]
        q.append(v)

    def fan(self, v, out):
        """reflexChain::outputFan."""
        out.append([v] + (list(self.q) if self.inc else self.q[::-1]))


def _chain_fan(top, chain, lo, hi, bot, increasing, out):
    r = Reflex(increasing)
    r.add(top, out)
    for i in range(lo, hi + 1):
        r.add(chain[i], out)
    r.add(bot, out)


def rec_gen(top, bot, inc, ic, ie, dec, dc, de, out, comp=comp_y):
    """monoTriangulationRecGen (comp_y) / monoTriangulationRecFunGen; the recursion as a
    loop."""
    while True:
        if ic > ie and dc > de:
            return
        if ic > ie:
            _chain_fan(top, dec, dc, de, bot, 0, out)
            return
        if dc > de:
            _chain_fan(top, inc, ic, ie, bot, 1, out)
            return
        if comp(inc[ic], dec[dc]) <= 0:
            r = Reflex(0)
            r.add(top, out)
            i = dc
            while i <= de and comp(inc[ic], dec[i]) <= 0:
                r.add(dec[i], out)
                i += 1
            r.fan(inc[ic], out)
            top, dc = dec[i - 1], i
        else:
            r = Reflex(1)
            r.add(top, out)
            i = ic
            while i <= ie and comp(inc[i], dec[dc]) > 0:
                r.add(inc[i], out)
                i += 1
            r.fan(dec[dc], out)
            top, ic = inc[i - 1], i


def rec(top, bot, inc, ic, dec, dc, out):
    """monoTriangulationRec (vertexArray form)."""
    rec_gen(top, bot, inc, ic, len(inc) - 1, dec, dc, len(dec) - 1, out)


def mono2(top, bot, chain, lo, hi, increasing, out):
    """monoTriangulation2: one chain between top and bot."""
    while True:
        if lo > hi:
            return
        if lo == hi:
            out.append([chain[lo], bot, top] if increasing else [chain[lo], top, bot])
            return
        if increasing and bot[1] == chain[hi][1]:
            out.append([bot, chain[hi - 1], chain[hi]])
            hi -= 1
            continue
        if not increasing and top[1] == chain[lo][1]:
            out.append([top, chain[lo + 1], chain[lo]])
            lo += 1
            continue
        _chain_fan(top, chain, lo, hi, bot, increasing, out)
        return


def mono_fun(loop, comp, out):
    """monoTriangulationFun on a polygon of 2-point lines (the heads, in order)."""
    n = len(loop)
    t = b = 0
    for k in range(1, n):
        if comp(loop[t], loop[k]) < 0:
            t = k
        if comp(loop[b], loop[k]) > 0:
            b = k
    inc = [loop[k % n] for k in range(t + 1, t + (b - t) % n)]
    dec = [loop[k % n] for k in range(t - 1 + n, t - 1 + n - ((t - b) % n - 1), -1)]
    if inc or dec:
        rec_gen(loop[t], loop[b], inc, 0, len(inc) - 1, dec, 0, len(dec) - 1, out, comp)


def _is_cusp_x(p, t, n):
    return ((comp_x(t, p) != -1 and comp_x(t, n) != -1)
            or (comp_x(t, p) != 1 and comp_x(t, n) != 1))


def _is_reflex_x(a, b, c):
    """partitionX.cc isReflexX (scaled by 10 in float)."""
    bx, by = f32(10 * f32(b[0] - a[0])), f32(10 * f32(b[1] - a[1]))
    cx, cy = f32(10 * f32(c[0] - a[0])), f32(10 * f32(c[1] - a[1]))
    return float(f32(f32(bx * cy) - f32(cx * by))) < -CONCAVITY_ZERO


def interior_cusps_x(loop):
    """findInteriorCuspsX: the indices of the interior u cusps."""
    n = len(loop)
    return [k for k in range(n)
            if _is_cusp_x(loop[k - 1], loop[k], loop[(k + 1) % n])
            and _is_reflex_x(loop[k - 1], loop[k], loop[(k + 1) % n])]


def _split_at_cusp(loop, c, out):
    """polygonConvert + findDiagonal_singleCuspX + connectDiagonal_2slines, then
    monoTriangulationFun(compV2InX) on both halves; False if no diagonal is found."""
    p = loop[c:] + loop[:c]
    minimal = comp_x(p[0], p[1]) == -1
    want = 1 if minimal else -1
    k = next((k for k in range(1, len(p)) if comp_x(p[0], p[k]) == want), None)
    if k is None:
        return False
    mono_fun([p[k]] + p[:k], comp_x, out)
    mono_fun([p[0]] + p[k:], comp_x, out)
    return True


def mono_opt(loop, out):
    """monoTriangulationOpt."""
    cusps = interior_cusps_x(loop)
    if not cusps or (len(cusps) == 1 and not _split_at_cusp(loop, cusps[0], out)):
        mono_fun(loop, comp_x, out)
    elif len(cusps) > 1:
        mono_fun(loop, comp_y, out)


def rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, out):
    """monoTriangulationRecGenOpt: the two chains as one polygon, triangulated in u."""
    loop = [top] + inc[ic:ie + 1] + [bot] + dec[dc:de + 1][::-1]
    cusps = interior_cusps_x(loop)
    if not cusps or (len(cusps) == 1 and not _split_at_cusp(loop, cusps[0], out)):
        mono_fun(loop, comp_x, out)
    elif len(cusps) > 1:
        for part in mono_poly_part(loop):
            mono_fun(part, comp_x, out)


class _Line:
    """A 2-point directedLine of a ring: its head and the ring links."""
    __slots__ = ('head', 'next', 'prev')

    def __init__(self, head):
        self.head = head
        self.next = self.prev = self


def _ring(loop):
    lines = [_Line(p) for p in loop]
    for a, b in zip(lines, lines[1:] + lines[:1]):
        a.next, b.prev = b, a
    return lines[0]


def _heads(line):
    out, a = [], line
    while True:
        out.append(a.head)
        a = a.next
        if a is line:
            return out


def _diagonal(v1, v2):
    """directedLine::connectDiagonal_2slines: (the ring from v2's head on through v1, the
    ring from v1's head on through v2)."""
    dec, inc = _Line(v2.head), _Line(v1.head)
    v1p, v2p = v1.prev, v2.prev
    v1.prev, v2p.next, dec.next, dec.prev = dec, dec, v1, v2p
    v2.prev, v1p.next, inc.next, inc.prev = inc, inc, v2, v1p
    return dec, inc


def mono_poly_part(loop):
    """monoPolyPart.cc monoPolyPart (Zicheng Liu's linear partition of a v-monotone
    polygon into uv-monotone ones): the parts' vertex loops in libGLU's list order."""
    poly = _ring(loop)
    if poly.prev is poly or poly.prev is poly.next or poly.prev.prev is poly.next:
        return [loop]
    top = bot = poly
    a = poly.next
    while a is not poly:
        if comp_y(top.head, a.head) < 0:
            top = a
        if comp_y(bot.head, a.head) > 0:
            bot = a
        a = a.next

    def u_max(v):
        return comp_x(v.prev.head, v.head) == -1 and comp_x(v.next.head, v.head) == -1

    def u_min(v):
        return comp_x(v.prev.head, v.head) == 1 and comp_x(v.next.head, v.head) == 1

    def next_extreme(start, forward, is_extreme, better):
        """The next u-extreme vertex from ``start`` (or bot) and the extreme one met."""
        ext, v = start, start.next if forward else start.prev
        while v is not bot:
            if better(v.head[0], ext.head[0]):
                ext = v
            if is_extreme(v):
                return v, ext
            v = v.next if forward else v.prev
        if better(bot.head[0], ext.head[0]):
            ext = bot
        return bot, ext

    A, C = next_extreme(top, True, u_max, lambda x, y: x < y)
    B, D = next_extreme(top, False, u_min, lambda x, y: x > y)
    if C.head[0] >= D.head[0]:
        return [loop]

    def above(v, w, forward):
        while comp_y(v.head, w.head) == 1:
            v = v.next if forward else v.prev
        return v.prev if forward else v.next
    G = above(top, B, True)
    H = above(top, A, False)
    parts, current = [], poly
    while True:
        if A is bot and B is bot:
            parts.insert(0, current)
            return [_heads(p) for p in parts]
        if comp_y(A.head, B.head) == 1:
            E, v = None, C
            while v is not D:
                if v.head[0] >= A.head[0]:
                    E = v
                    break
                v = v.prev
            E = D if E is None else E
            if E.head[0] > H.head[0]:
                E = H
            p1, p2 = _diagonal(A, E)
            parts.insert(0, p2)
            current = p1
            if E is D:
                D = p1
            if E is H:
                H = p1
            if G.head[1] >= A.head[1]:
                G = A
            A, C = next_extreme(A, True, u_max, lambda x, y: x < y)
            H = bot if A is bot else above(H, A, False)
        else:
            F, v = None, D
            while v is not C:
                if v.head[0] <= B.head[0]:
                    F = v
                    break
                v = v.next
            F = C if F is None else F
            if F.head[0] < G.head[0]:
                F = G
            p1, p2 = _diagonal(F, B)
            parts.insert(0, p2)
            current = p1
            B = p1
            if H.head[1] >= B.head[1]:
                H = p1
            B, D = next_extreme(B, False, u_min, lambda x, y: x > y)
            G = bot if B is bot else above(G, B, True)


# ------------------------------------------------------------------ sampleMonoPoly.cc
def _edges_intersect_gen(a, b, c, d):
    """polyDBG.cc DBG_edgesIntersectGen."""
    return (f32(area(a, b, c) * area(a, b, d)) < 0
            and f32(area(c, d, a) * area(c, d, b)) < 0)


def intersect_chain(chain, s, e, a, b):
    """DBG_intersectChain."""
    return any(_edges_intersect_gen(chain[i], chain[i + 1], a, b) for i in range(s, e - 1))


def triangulate_xy_mono(upper, lower, out):
    """triangulateXYMono: two u-monotone chains, left to right."""
    nu, nl = len(upper), len(lower)
    if upper[0][0] <= lower[0][0]:
        i, j, left = 1, 0, upper[0]
    else:
        i, j, left = 0, 1, lower[0]
    while True:
        if i >= nu:
            if j < nl - 1:
                out.append([left] + lower[j:])
            return
        if j >= nl:
            if i < nu - 1:
                out.append([left] + upper[i:][::-1])
            return
        if upper[i][0] <= lower[j][0]:
            k = i
            while k < nu and not upper[k][0] > lower[j][0]:
                k += 1
            k -= 1
            out.append([lower[j]] + upper[i:k + 1][::-1] + [left])
            i, left = k + 1, upper[k]
        else:
            fan = [upper[i], left]
            k = j
            while k < nl and not lower[k][0] >= upper[i][0]:
                fan.append(lower[k])
                k += 1
            out.append(fan)
            j, left = k, lower[k - 1]


def strip_of_fan_left(chain, large, small, grid, vline, ulo, uhi, out, grid_up):
    """stripOfFanLeft."""
    gv = grid.v[vline]
    trim = chain[small:large + 1] if grid_up else chain[small:large + 1][::-1]
    pts = [(grid.u[i], gv) for i in range(ulo, uhi + 1)]
    if grid_up:
        triangulate_xy_mono(pts, trim, out)
    else:
        triangulate_xy_mono(trim, pts, out)


def strip_of_fan_right(chain, large, small, grid, vline, ulo, uhi, out, grid_up):
    """stripOfFanRight."""
    gv = grid.v[vline]
    trim = chain[small:large + 1] if not grid_up else chain[small:large + 1][::-1]
    pts = [(grid.u[i], gv) for i in range(ulo, uhi + 1)]
    if grid_up:
        triangulate_xy_mono(pts, trim, out)
    else:
        triangulate_xy_mono(trim, pts, out)


def _both_corners(left, ls, le, right, rs, re, i1, i2, lgp, rgp, up):
    """findUpCorners / findDownCorners where both chains have a point beyond the grid
    line: the nearer one is one corner; the other is the chain's extreme point up to the
    other chain's point, unless the grid point would see past it."""
    beyond = (lambda a, b: a > b) if up else (lambda a, b: a < b)

    def scan(chain, i, s, e):
        return range(i - 1, s - 1, -1) if up else range(i + 1, e + 1)
    if (left[i1][1] <= right[i2][1]) if up else (left[i1][1] >= right[i2][1]):
        tmax, ti = left[i1][0], i1
        for i in scan(left, i1, ls, le):
            if beyond(left[i][1], right[i2][1]):
                break
            if left[i][0] > tmax:
                ti, tmax = i, left[i][0]
        if intersect_chain(left, ls, le, rgp, right[i2]):
            return 0, i1, 0, i1
        if tmax >= right[i2][0] or tmax >= rgp[0]:
            return 0, i1, 0, ti
        return 0, i1, 2, i2
    tmin, ti = right[i2][0], i2
    for i in scan(right, i2, rs, re):
        if beyond(right[i][1], left[i1][1]):
            break
        if right[i][0] < tmin:
            ti, tmin = i, right[i][0]
    if intersect_chain(right, rs, re, lgp, left[i1]):
        return 2, i2, 2, i2
    if tmin <= left[i1][0] or tmin <= lgp[0]:
        return 2, ti, 2, i2
    return 0, i1, 2, i2


def find_up_corners(top, left, ls, le, right, rs, re, v, uleft, uright):
    """findUpCorners: (left where, left index, right where, right index); where 0 left
    chain, 1 top vertex, 2 right chain."""
    lgp, rgp = (uleft, v), (uright, v)
    i1 = first_above_equal_gen(left, v, ls, le)
    i2 = first_above_equal_gen(right, v, rs, re)
    if i2 >= ls:                 # (sic: libGLU compares with the left start)
        i2 = skip_equality_from_start(right, v, i2, re)
    lw = li = rw = ri = None
    if i1 < ls and i2 < rs:
        return 1, None, 1, None
    if i1 < ls:
        rw, ri = 2, i2
        tmin, ti = right[i2][0], i2
        for i in range(i2 - 1, rs - 1, -1):
            if right[i][0] < tmin:
                tmin, ti = right[i][0], i
        if intersect_chain(right, rs, re, lgp, top):
            lw, li = 2, i2
        elif top[0] < tmin:
            lw = 1
        else:
            lw, li = 2, ti
    elif i2 < rs:
        lw, li = 0, i1
        tmax, ti = left[i1][0], i1
        for i in range(i1 - 1, ls - 1, -1):
            if left[i][0] > tmax:
                tmax, ti = left[i][0], i
        if intersect_chain(left, ls, le, rgp, top):
            rw, ri = 0, i1
        elif top[0] > tmax:
            rw = 1
        else:
            rw, ri = 0, ti
    else:
        lw, li, rw, ri = _both_corners(left, ls, le, right, rs, re, i1, i2, lgp, rgp, True)
    return lw, li, rw, ri


def find_down_corners(bot, left, ls, le, right, rs, re, v, uleft, uright):
    """findDownCorners."""
    lgp, rgp = (uleft, v), (uright, v)
    i1 = below_gen(left, v, ls, le)
    i2 = below_gen(right, v, rs, re)
    if i2 <= re:
        i2 = skip_equality_from_start(right, v, i2, re)
    lw = li = rw = ri = None
    if i1 > le and i2 > re:
        return 1, None, 1, None
    if i1 > le:
        rw, ri = 2, i2
        tmin, ti = right[i2][0], i2
        for i in range(i2 + 1, re + 1):
            if right[i][0] < tmin:
                ti, tmin = i, right[i][0]
        if intersect_chain(right, rs, re, lgp, bot):
            lw, li = 2, i2
        elif bot[0] < tmin:
            lw = 1
        else:
            lw, li = 2, ti
    elif i2 > re:
        lw, li = 0, i1
        ti = i1
        while ti <= le and not left[ti][1] < v:
            ti += 1
        if ti > le:
            rw = 1
        else:
            tmax = left[ti][0]
            for i in range(ti, le + 1):
                if left[i][0] > tmax:
                    ti, tmax = i, left[i][0]
            if intersect_chain(left, ls, le, rgp, bot):
                rw, ri = 0, i1
            elif bot[0] > tmax:
                rw = 1
            else:
                rw, ri = 0, ti
    else:
        lw, li, rw, ri = _both_corners(left, ls, le, right, rs, re, i1, i2, lgp, rgp, False)
    return lw, li, rw, ri


def find_neck(left, bl, right, br, lgc, rgc, gstart):
    """findNeckF: (neck left, neck right) or None."""
    if bl >= len(left) or br >= len(right):
        return None
    v = min(left[bl][1], right[br][1])
    i = gstart
    while i < lgc.n and not (lgc.v(i) <= v and lgc.ulines[i] <= rgc.ulines[i]):
        i += 1
    if i == lgc.n:
        return None
    gv = lgc.v(i)
    bl2 = max(first_above_equal_gen(left, gv, bl, len(left) - 1) - 1, bl)
    br2 = max(first_above_equal_gen(right, gv, br, len(right) - 1) - 1, br)
    ti, t = bl, left[bl][0]
    for k in range(bl + 1, bl2 + 1):
        if left[k][0] > t:
            t, ti = left[k][0], k
    nl = ti
    ti, t = br, right[br][0]
    for k in range(br + 1, br2 + 1):
        if right[k][0] < t:
            t, ti = right[k][0], k
    return nl, ti


def grid_indices(loop, top, first, last, grid):
    """findLeftGridIndices + findRightGridIndices: per grid line first..last the
    leftmost / rightmost grid index inside and the inner indices (float formulas)."""
    n = len(loop)
    n_u, umin, umax = grid.n_u, grid.u_min, grid.u_max
    span, nm1 = f32(umax - umin), f32(n_u - 1)

    def frac(x):
        return f32(f32(f32(x - umin) / span) * nm1)

    left, left_in, right, right_in = [], [], [], []
    # left chain: edges from the top forwards (head above tail)
    e = top                                   # edge e: loop[e] -> loop[e + 1]
    vtail = f32(grid.v[first] + 1.0)
    tmax = umin
    horiz, slop = False, f32(0.0)
    for i in range(first, last - 1, -1):
        gv = grid.v[i]
        if vtail > gv:
            while True:
                vtail = loop[(e + 1) % n][1]
                if not vtail > gv:
                    break
                nx = loop[(e + 1) % n][0]
                tmax = tmax if tmax > nx else nx
                e = (e + 1) % n
            head, tail = loop[e], loop[(e + 1) % n]
            if abs(float(f32(head[1] - vtail))) < ZERO:
                horiz = True
            else:
                horiz = False
                slop = f32(f32(head[0] - tail[0]) / f32(head[1] - vtail))
        head, tail = loop[e], loop[(e + 1) % n]
        if horiz:
            x = head[0] if head[0] > tail[0] else tail[0]
        else:
            x = f32(f32(slop * f32(gv - vtail)) + tail[0])
        tmax = tmax if tmax > x else x
        if x < umin and float(x) >= float(umin) - ZERO:
            x = umin
        if x > umax and float(x) <= float(umax) + ZERO:
            x = umax
        idx = n_u - 1 if x == umax else int(frac(x)) + 1
        left.append(min(idx, n_u - 1))
        left_in.append(int(frac(tmax)) + 1)
        tmax = x
    # right chain: edges from the top backwards (edge loop[e-1] -> loop[e], head below)
    e = (top - 1) % n                         # edge head loop[e], tail loop[e + 1]
    vhead = loop[(e + 1) % n][1]
    tmin = umax
    slop = f32(0.0)
    for i in range(first, last - 1, -1):
        gv = grid.v[i]
        if vhead >= gv:
            while True:
                vhead = loop[e][1]
                if not vhead > gv:
                    break
                tmin = tmin if not tmin > loop[e][0] else loop[e][0]
                e = (e - 1) % n
            while loop[e][1] == gv:
                e = (e - 1) % n
            head, tail = loop[e], loop[(e + 1) % n]
            slop = f32(f32(tail[0] - head[0]) / f32(tail[1] - head[1]))
        head = loop[e]
        x = f32(f32(slop * f32(gv - head[1])) + head[0])
        if x < umin:
            x = umin
        elif x > umax:
            x = umax
        tmin = tmin if not tmin > x else x
        right.append(0 if x == umin else int(math.ceil(float(frac(x)))) - 1)
        right_in.append(int(math.ceil(float(frac(tmin)))) - 1)
        tmin = x
    return left, left_in, right, right_in


# ------------------------------------------------------------- sampleComp*.cc
def single_trim_edge_region_gen(top, bot, chain, cs, ce, gc, g0, g1, other,
                                u0, u1, d0, d1, out, left):
    """sampleLeftSingleTrimEdgeRegionGen (``left``) / sampleRightSingleTrimEdgeRegionGen:
    the chain against the grid chain's end points (their stair-case fans first) and the
    other chain's up and down sections."""
    arr = [other[i] for i in range(u0, u1 + 1)]
    arr.append(gc.verts[g0])
    for i in range(g0 + 1, g1 + 1):
        arr.append(gc.verts[i])
        (gc.left_end_fan if left else gc.right_end_fan)(i, out)
    arr += [other[i] for i in range(d0, d1 + 1)]
    if left:
        rec_gen(top, bot, chain, cs, ce, arr, 0, len(arr) - 1, out)
    else:
        rec_gen(top, bot, arr, 0, len(arr) - 1, chain, cs, ce, out)


def single_trim_edge_region(upper, lower, gc, b, e, out, left):
    """sampleLeftSingleTrimEdgeRegion / sampleRightSingleTrimEdgeRegion."""
    arr = [gc.verts[b]]
    for i in range(b + 1, e + 1):
        arr.append(gc.verts[i])
        (gc.left_end_fan if left else gc.right_end_fan)(i, out)
    mono2(upper, lower, arr, 0, e - b, 0 if left else 1, out)


def _check_middle(chain, b, e, vup, vbelow):
    return any(vbelow < chain[i][1] < vup for i in range(b, e + 1))


def left_one_grid_step(left, b, e, gc, s, out):
    """sampleLeftOneGridStep (and its NoMiddle case)."""
    if not _check_middle(left, b, e, gc.v(s), gc.v(s + 1)):
        gc.left_end_fan(s + 1, out)
        mono2(gc.verts[s], gc.verts[s + 1], left, b, e, 1, out)
        return
    g = gc.grid.u
    inner, upper, lower = gc.inner[s + 1], gc.ulines[s], gc.ulines[s + 1]
    uv, lv = gc.v(s), gc.v(s + 1)
    loop = ([(g[i], uv) for i in range(inner, upper - 1, -1)] + left[b:e + 1]
            + [(g[i], lv) for i in range(lower, inner + 1)])
    mono_opt(loop, out)


def right_one_grid_step(right, b, e, gc, s, out):
    """sampleRightOneGridStep (and its NoMiddle case)."""
    if not _check_middle(right, b, e, gc.v(s), gc.v(s + 1)):
        gc.right_end_fan(s + 1, out)
        mono2(gc.verts[s], gc.verts[s + 1], right, b, e, 0, out)
        return
    g = gc.grid.u
    inner, upper, lower = gc.inner[s + 1], gc.ulines[s], gc.ulines[s + 1]
    uv, lv = gc.v(s), gc.v(s + 1)
    loop = ([(g[i], uv) for i in range(upper, inner - 1, -1)]
            + [(g[i], lv) for i in range(inner, lower + 1)] + right[b:e + 1][::-1])
    mono_opt(loop, out)


def left_strip_rec_f(left, tl, bl, gc, gs, ge, out):
    """sampleLeftStripRecF."""
    while True:
        if tl > bl or gs >= ge:
            return
        second = gc.v(gs + 1)
        i1 = tl
        while left[i1][1] > second:
            i1 += 1
            if i1 > bl:
                break
        if i1 > bl or left[i1][1] < second:
            i1 -= 1
        left_one_grid_step(left, tl, i1, gc, gs, out)
        if left[i1][1] == second:
            tl, gs = i1, gs + 1
            continue
        if i1 < bl:
            upper, lower = left[i1], left[i1 + 1]
            i2 = gs + 1
            while gc.v(i2) >= lower[1]:
                i2 += 1
                if i2 > ge:
                    break
            i2 -= 1
            single_trim_edge_region(upper, lower, gc, gs + 1, i2, out, True)
            tl, gs = i1 + 1, i2
            continue
        return


def right_strip_rec_f(right, tr, br, gc, gs, ge, out):
    """sampleRightStripRecF."""
    while True:
        if tr > br or gs >= ge:
            return
        second = gc.v(gs + 1)
        i1 = tr
        while right[i1][1] >= second:
            i1 += 1
            if i1 > br:
                break
        i1 -= 1
        right_one_grid_step(right, tr, i1, gc, gs, out)
        if right[i1][1] == second:
            tr, gs = i1, gs + 1
            continue
        if i1 < br:
            upper, lower = right[i1], right[i1 + 1]
            i2 = gs + 1
            while gc.v(i2) > lower[1]:
                i2 += 1
                if i2 > ge:
                    break
            i2 -= 1
            single_trim_edge_region(upper, lower, gc, gs + 1, i2, out, False)
            tr, gs = i1 + 1, i2
            continue
        return


def comp_side(top, bot, left, ls, le, right, rs, re, gc, g1, g2, uw, ui, dw, di, out,
              is_left):
    """sampleCompLeft (``is_left``: the left chain against the left grid chain) /
    sampleCompRight: the corners read, then one region between the corners, or two and
    the strip between them where a trim vertex lies between the component's lines."""
    own, chain, s, e = (0, left, ls, le) if is_left else (2, right, rs, re)
    other, os_, oe = (right, rs, re) if is_left else (left, ls, le)
    mid1 = below_gen(chain, gc.v(g1), s, e)
    mid2 = -1
    gm1 = gm2 = 0
    if mid1 <= e and g1 < g2 and chain[mid1][1] >= gc.v(g2):
        mid2 = above_gen(chain, gc.v(g2), mid1, e)
        if is_left:
            gm1 = gc.lookfor(chain[mid1][1], g1, g2)
            gm2 = 1 + gc.lookfor(chain[mid2][1], gm1, g2)
        else:
            t = chain[mid1][1]
            gm1 = g1
            if gc.v(g1) != t:
                while gc.v(gm1) > t:
                    gm1 += 1
                gm1 -= 1
            t = chain[mid2][1]
            gm2 = gm1 + 1
            while gm2 <= g2 and not gc.v(gm2) <= t:
                gm2 += 1
    if uw == own:
        ctop, cs, oue = chain[ui], ui + 1, -1
    else:
        ctop, cs, oue = top, s, (-1 if uw == 1 else ui)
    if dw == own:
        cbot, ce, ods = chain[di], di - 1, oe + 1
    else:
        cbot, ce, ods = bot, e, (oe + 1 if dw == 1 else di)
    if mid2 >= 0:
        single_trim_edge_region_gen(ctop, chain[mid1], chain, cs, mid1 - 1, gc, g1, gm1,
                                    other, os_, oue, 0, -1, out, is_left)
        single_trim_edge_region_gen(chain[mid2], cbot, chain, mid2 + 1, ce, gc, gm2, g2,
                                    other, 0, -1, ods, oe, out, is_left)
        (left_strip_rec_f if is_left else right_strip_rec_f)(chain, mid1, mid2, gc, gm1, gm2,
                                                             out)
    else:
        single_trim_edge_region_gen(ctop, cbot, chain, cs, ce, gc, g1, g2,
                                    other, os_, oue, ods, oe, out, is_left)


def _top_segment(chain, s, e, u, left):
    """findTopLeftSegment (``left``) / findTopRightSegment: (small, large), large the last
    point at or beyond u (right of it for the left chain), [small, large] strictly
    u-monotone."""
    def beyond(x, y):
        return x >= y if left else x <= y
    i = e
    while i >= s and not beyond(chain[i][0], u):
        i -= 1
    large, small = i, None
    if large >= s:
        i = large
        while i > s and not beyond(chain[i][0], chain[i - 1][0]):
            i -= 1
        small = i
    return small, large


def top_right_with_grid_line(top, right, rs, re, grid, gv, lu, ru, out):
    """sampleTopRightWithGridLine + ...Post."""
    if re < rs:
        grid.fan_with_point(gv, lu, ru, top, out)
        return
    small, large = _top_segment(right, rs, re, grid.u[ru], False)
    if large < re:
        ttop = right[large] if large >= rs else top
        rec_gen_opt(ttop, (grid.u[ru], grid.v[gv]), [], 1, 0, right, large + 1, re, out)
    if large >= rs:
        strip_of_fan_right(right, large, small, grid, gv, lu, ru, out, 0)
        mono2(top, (grid.u[lu], grid.v[gv]), right, rs, small, 0, out)
    else:
        grid.fan_with_point(gv, lu, ru, top, out)


def _comp_top_simple_opt(grid, gv, top, bot, inc, ic, ie, dec, dc, de, out):
    """sampleCompTopSimpleOpt."""
    while True:
        if gv <= 0 or de < dc or ie < ic or grid.v[gv + 1] >= top[1]:
            rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, out)
            return
        cur = grid.v[gv + 1]
        if inc[ie][1] <= cur and dec[de][1] < cur:
            i = ie
            while i >= ic and not inc[i][1] > cur:
                i -= 1
            i += 1
            j = de
            while j >= dc and not dec[j][1] >= cur:
                j -= 1
            j += 1
            if inc[i][1] <= dec[j][1]:
                k = j
                while k <= de and not dec[k][1] < inc[i][1]:
                    k += 1
                ti = j
                tmin = f32(abs(inc[i][0] - dec[j][0]))
                for l in range(j + 1, k):
                    d = f32(abs(inc[i][0] - dec[l][0]))
                    if d <= tmin:
                        tmin, ti = d, l
                rec_gen_opt(dec[ti], bot, inc, i, ie, dec, ti + 1, de, out)
                gv, bot, ie, de = gv + 1, inc[i], i - 1, ti
            else:
                k = i
                while k <= ie and not inc[k][1] <= dec[j][1]:
                    k += 1
                ti = i
                tmin = f32(abs(inc[i][0] - dec[j][0]))
                for l in range(i + 1, k):
                    d = f32(abs(inc[l][0] - dec[j][0]))
                    if d <= tmin:
                        tmin, ti = d, l
                rec_gen_opt(inc[ti], bot, inc, ti + 1, ie, dec, j, de, out)
                gv, bot, ie, de = gv + 1, dec[j], ti, j - 1
        else:
            gv += 1


def comp_top_simple(top, left, ls, right, rs, lgc, rgc, g1, uw, ui, rw, ri, out):
    """sampleCompTopSimple."""
    grid = lgc.grid
    gv, glu, gru = lgc.vline(g1), lgc.ulines[g1], rgc.ulines[g1]
    pts = [(grid.u[i], grid.v[gv]) for i in range(gru, glu - 1, -1)]
    ars = rs if uw != 2 else ui + 1
    are = rs - 1 if rw != 2 else ri
    actual_right = right[ars:are + 1] + pts
    ale = ls - 1 if uw != 0 else ui
    als = ls if rw != 0 else ri + 1
    if uw == 0:
        atop = left[ri] if rw == 0 else top
    elif uw == 1:
        atop = top
    else:
        atop = right[ui]
    abot = pts[-1]
    if left[ale][1] == abot[1]:
        _comp_top_simple_opt(grid, gv, atop, left[ale], left, als, ale - 1,
                             actual_right, 0, len(actual_right) - 1, out)
    else:
        _comp_top_simple_opt(grid, gv, atop, abot, left, als, ale,
                             actual_right, 0, len(actual_right) - 2, out)


def comp_top(top, left, ls, right, rs, lgc, rgc, g1, uw, ui, rw, ri, out):
    """sampleCompTop."""
    if uw == 1 and rw == 1:
        lgc.grid.fan_with_point(lgc.vline(g1), lgc.ulines[g1], rgc.ulines[g1], top, out)
    elif uw != 0:
        if uw == 1:
            trs, ttop = rs, top
        else:
            trs, ttop = ui + 1, right[ui]
        top_right_with_grid_line(ttop, right, trs, ri, rgc.grid, lgc.vline(g1),
                                 lgc.ulines[g1], rgc.ulines[g1], out)
    else:
        comp_top_simple(top, left, ls, right, rs, lgc, rgc, g1, uw, ui, rw, ri, out)


def _bot_segment(chain, e, corner, u, left):
    """findBotLeftSegment (``left``) / findBotRightSegment: (mono, pass), pass the first
    point at or beyond u, [pass, mono] strictly u-monotone."""
    def beyond(x, y):
        return x >= y if left else x <= y
    i = corner
    while i <= e and not beyond(chain[i][0], u):
        i += 1
    pas, mono = i, None
    if pas <= e:
        i = pas
        while i < e and not beyond(chain[i][0], chain[i + 1][0]):
            i += 1
        mono = i
    return mono, pas


def bot_right_with_grid_line(bot, right, re, corner, grid, gv, lu, ru, out):
    """sampleBotRightWithGridLine + ...Post."""
    if re < corner:
        grid.fan_with_point(gv, lu, ru, bot, out)
        return
    mono, pas = _bot_segment(right, re, corner, grid.u[ru], False)
    if pas > corner:
        tbot = right[pas] if pas <= re else bot
        mono2((grid.u[ru], grid.v[gv]), tbot, right, corner, pas - 1, 0, out)
    if pas <= re:
        opt = not bot[0] <= grid.u[lu] and not any(right[i][0] <= bot[0]
                                                   for i in range(mono, re + 1))
        if opt:
            mid = lu
            while grid.u[mid] <= bot[0]:
                mid += 1
                if mid > ru:
                    break
            mid -= 1
            grid.fan_with_point(gv, lu, mid, bot, out)
            strip_of_fan_right(right, mono, pas, grid, gv, mid, ru, out, 1)
            mono2((grid.u[mid], grid.v[gv]), bot, right, mono, re, 0, out)
        else:
            strip_of_fan_right(right, mono, pas, grid, gv, lu, ru, out, 1)
            mono2((grid.u[lu], grid.v[gv]), bot, right, mono, re, 0, out)
    else:
        grid.fan_with_point(gv, lu, ru, bot, out)


def bot_left_with_grid_line(bot, left, le, corner, grid, gv, lu, ru, out):
    """sampleBotLeftWithGridLine + ...Post."""
    if le < corner:
        grid.fan_with_point(gv, lu, ru, bot, out)
        return
    mono, pas = _bot_segment(left, le, corner, grid.u[lu], True)
    if pas > corner:
        tbot = left[pas] if pas <= le else bot
        mono2((grid.u[lu], grid.v[gv]), tbot, left, corner, pas - 1, 1, out)
    if pas <= le:
        strip_of_fan_left(left, mono, pas, grid, gv, lu, ru, out, 1)
        mono2((grid.u[ru], grid.v[gv]), bot, left, mono, le, 1, out)
    else:
        grid.fan_with_point(gv, lu, ru, bot, out)


def comp_bot_simple(bot, left, le, right, re, lgc, rgc, g, lw, li, rw, ri, out):
    """sampleCompBotSimple."""
    grid = lgc.grid
    gv, glu, gru = lgc.vline(g), lgc.ulines[g], rgc.ulines[g]
    pts = [(grid.u[i], grid.v[gv]) for i in range(gru, glu - 1, -1)]
    ale = le if rw != 0 else ri - 1
    als = le + 1 if lw != 0 else li
    actual_left = pts + left[als:ale + 1]
    ars = re + 1 if rw != 2 else ri
    are = re if lw != 2 else li - 1
    if rw == 2:
        abot = right[li] if lw == 2 else bot
    elif rw == 1:
        abot = bot
    else:
        abot = left[ri]
    atop = pts[0]
    if right[ars][1] == atop[1]:
        rec_gen_opt(right[ars], abot, actual_left, 0, len(actual_left) - 1,
                    right, ars + 1, are, out)
    else:
        rec_gen_opt(atop, abot, actual_left, 1, len(actual_left) - 1, right, ars, are, out)


def comp_bot(bot, left, le, right, re, lgc, rgc, g, lw, li, rw, ri, out):
    """sampleCompBot."""
    if lw == 1 and rw == 1:
        lgc.grid.fan_with_point(lgc.vline(g), lgc.ulines[g], rgc.ulines[g], bot, out)
    elif lw != 0:
        if lw == 1:
            tre, tbot = re, bot
        else:
            tre, tbot = li - 1, right[li]
        bot_right_with_grid_line(tbot, right, tre, ri, rgc.grid, lgc.vline(g),
                                 lgc.ulines[g], rgc.ulines[g], out)
    elif rw != 2:
        if rw == 1:
            tle, tbot = le, bot
        else:
            tle, tbot = ri - 1, left[ri]
        bot_left_with_grid_line(tbot, left, tle, li, lgc.grid, lgc.vline(g),
                                lgc.ulines[g], rgc.ulines[g], out)
    else:
        comp_bot_simple(bot, left, le, right, re, lgc, rgc, g, lw, li, rw, ri, out)


def mono_poly_rec(top, bot, left, ls, right, rs, lgc, rgc, gs, out, blocks):
    """sampleMonoPolyRec, the recursion as a loop: each connected component of grid
    lines with inner points sampled (sampleConnectedComp), the rest triangulated."""
    while True:
        if top[1] <= bot[1]:
            return
        i = gs
        while i < lgc.n and not lgc.v(i) < top[1]:
            i += 1
        i1, skipped = i, 0
        while i1 < lgc.n and not lgc.ulines[i1] <= rgc.ulines[i1]:
            skipped += 1
            i1 += 1
        if i1 >= lgc.n:
            if skipped < 2:
                rec_gen_opt(top, bot, left, ls, len(left) - 1, right, rs, len(right) - 1, out)
            else:
                rec(top, bot, left, ls, right, rs, out)
            return
        i2 = i1 + 1
        if i2 < lgc.n:
            while lgc.inner[i2] <= rgc.inner[i2]:
                i2 += 1
                if i2 >= lgc.n:
                    break
        i2 -= 1
        bl = strict_below_gen(left, lgc.v(i2), ls, len(left) - 1)
        br = strict_below_gen(right, rgc.v(i2), rs, len(right) - 1)
        neck = find_neck(left, bl, right, br, lgc, rgc, i2)
        if neck is None:
            tbot = next_top = bot
            bl, br = len(left) - 1, len(right) - 1
            nls = nrs = 0
        else:
            nl, nr = neck
            if left[nl][1] <= right[nr][1]:
                tbot, bl, br, next_top, nls, nrs = left[nl], nl - 1, nr, right[nr], nl, nr + 1
            else:
                tbot, bl, br, next_top, nls, nrs = right[nr], nl, nr - 1, left[nl], nl + 1, nr
        uw, ui, urw, uri = find_up_corners(top, left, ls, bl, right, rs, br,
                                           lgc.v(i1), lgc.u(i1), rgc.u(i1))
        dw, di, drw, dri = find_down_corners(tbot, left, ls, bl, right, rs, br,
                                             lgc.v(i2), lgc.u(i2), rgc.u(i2))
        # sampleConnectedComp
        comp_side(top, tbot, left, ls, bl, right, rs, br, lgc, i1, i2, uw, ui, dw, di, out, True)
        comp_side(top, tbot, left, ls, bl, right, rs, br, rgc, i1, i2, urw, uri, drw, dri, out,
                  False)
        comp_top(top, left, ls, right, rs, lgc, rgc, i1, uw, ui, urw, uri, out)
        comp_bot(tbot, left, bl, right, br, lgc, rgc, i2, dw, di, drw, dri, out)
        blocks.append((lgc.vline(i1), lgc.vline(i2), lgc.inner[i1:i2 + 1], rgc.inner[i1:i2 + 1]))
        top, ls, rs, gs = next_top, nls, nrs, i2 + 1


def sample_mono_poly(loop, u_vals, v_vals, ulinear=False, vlinear=False):
    """sampleMonoPoly's general path (the grid has more than two lines each way):
    (fans, blocks)."""
    grid = Grid(u_vals, v_vals)
    fans, blocks = [], []
    n = len(loop)
    t = b = 0
    for k in range(1, n):
        if comp_y(loop[t], loop[k]) < 0:
            t = k
        if comp_y(loop[b], loop[k]) > 0:
            b = k
    vspan, vn = f32(grid.v_max - grid.v_min), f32(grid.n_v - 1)
    first = int(f32(f32(f32(loop[t][1] - grid.v_min) / vspan) * vn))
    last = int(f32(f32(f32(loop[b][1] - grid.v_min) / vspan) * vn)) + 1
    li, lin, ri, rin = grid_indices(loop, t, first, last, grid)
    lgc, rgc = GridChain(grid, first, li, lin), GridChain(grid, first, ri, rin)
    left = [loop[k % n] for k in range(t + 1, t + (b - t) % n)]
    right = [loop[k % n] for k in range(t - 1 + n, t - 1 + n - ((t - b) % n - 1), -1)]
    mono_poly_rec(loop[t], loop[b], left, 0, right, 0, lgc, rgc, 0, fans, blocks)
    return fans, blocks


def is_convex(dlines):
    """polyDBG.cc DBG_isConvex on directedLines."""
    n = len(dlines)
    return not any(area(d[0], d[-1], dlines[(k + 1) % n][-1]) < 0.0
                   for k, d in enumerate(dlines))


def is_u_direction(dlines):
    """DBG_is_U_direction: more points on the lines running in u than in v."""
    u = v = 0
    for d in dlines:
        if abs(float(f32(d[0][0] - d[-1][0]))) <= abs(float(f32(d[0][1] - d[-1][1]))):
            v += len(d)
        else:
            u += len(d)
    return u > v


def triangulate_xy_mono_tb(left, right, out):
    """monoTriangulation.cc triangulateXYMonoTB: two v-monotone chains, top to bottom
    (with libGLU's repeat of right[j] where the left chain runs out)."""
    nl, nr = len(left), len(right)
    if left[0][1] >= right[0][1]:
        i, j, top = 1, 0, left[0]
    else:
        i, j, top = 0, 1, right[0]
    while True:
        if i >= nl:
            if j < nr - 1:
                out.append([top] + [right[j]] * (nr - j))
            return
        if j >= nr:
            if i < nl - 1:
                out.append([top] + left[i:])
            return
        if left[i][1] >= right[j][1]:
            k = i
            while k < nl and not left[k][1] < right[j][1]:
                k += 1
            k -= 1
            out.append([right[j], top] + left[i:k + 1])
            i, top = k + 1, left[k]
        else:
            k = j
            while k < nr and not right[k][1] <= left[i][1]:
                k += 1
            k -= 1
            out.append([left[i]] + right[j:k + 1][::-1] + [top])
            j, top = k + 1, right[k]


def triangulate_convex_poly(dlines, ulinear, vlinear, out):
    """sampleMonoPoly.cc triangulateConvexPoly: a convex region on a two-line grid, in
    strips between its two chains (u-monotone ones or v-monotone ones)."""
    n = len(dlines)
    heads = [d[0] for d in dlines]
    t = b = 0
    for k in range(1, n):
        if comp_y(heads[t], heads[k]) < 0:
            t = k
        if comp_y(heads[b], heads[k]) > 0:
            b = k

    def walk(k, stop, test):
        while k != stop and not test(dlines[k]):
            k = (k + 1) % n
        return k
    lv = walk(t, b, lambda d: d[-1][0] >= d[0][0])
    rv = walk(b, t, lambda d: d[-1][0] <= d[0][0])
    if vlinear or (not ulinear and is_u_direction(dlines)):
        lower, upper, k = [], [], lv
        while k != rv:
            lower += dlines[k]
            k = (k + 1) % n
        k = (lv - 1) % n
        while k != (rv - 1) % n:
            upper += dlines[k][::-1]
            k = (k - 1) % n
        triangulate_xy_mono(upper, lower, out)
    else:
        left, right, k = [], [], t
        while k != b:
            left += dlines[k][1:]
            k = (k + 1) % n
        k = (t - 1) % n
        while k != (b - 1) % n:
            right += dlines[k][::-1][:-1]
            k = (k - 1) % n
        triangulate_xy_mono_tb(left, right, out)


def two_line_grid(loop, dlines, n_u, ulinear, vlinear, out):
    """sampleMonoPoly's cases for a grid of two lines in u or v: True where one of them
    triangulated the region, False to go on to the general path."""
    if ulinear and n_u == 2:
        mono_fun(loop, comp_y, out)
        return True
    if is_convex(dlines) and len(dlines) >= 4:
        triangulate_convex_poly(dlines, ulinear, vlinear, out)
        return True
    if vlinear or is_u_direction(dlines):
        cusps = interior_cusps_x(loop)
        if not cusps or (len(cusps) == 1 and not _split_at_cusp(loop, cusps[0], out)):
            mono_fun(loop, comp_x, out)
            return True
        return len(cusps) == 1
    return False


def slice_region(loop, u_vals, v_vals, ulinear=False, vlinear=False, dlines=None):
    """Slicer::slice_new's choice for a region that is not a rectangle: (fans, blocks).
    ``dlines``: the region as arcLoopToDLineLoop's lines, for sampleMonoPoly's two-line
    grid cases."""
    n_u, n_v = len(u_vals), len(v_vals)
    if ((n_u <= 2 or n_v <= 2) and ulinear) or (not ulinear and not vlinear
                                                 and n_u == 2 and n_v > 2):
        fans = []
        mono_fun(loop, comp_y, fans)              # monoTriangulationFunBackend
        return fans, []
    if n_u == 2 or n_v == 2:
        if dlines is None:
            raise NotReproduced('sampleMonoPoly with a two-line grid')
        fans = []
        if two_line_grid(loop, dlines, n_u, ulinear, vlinear, fans):
            return fans, []
    return sample_mono_poly(loop, u_vals, v_vals, ulinear, vlinear)
