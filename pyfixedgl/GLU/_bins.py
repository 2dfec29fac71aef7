"""libGLU's Bin of trim arcs through Subdivider::split (SGI libnurbs internals:
subdivider.cc split/join_s, intersect.cc partition/arc_split/classify_*, ccw.cc,
arcsorter.cc, bin.cc adopt), kept only for the order it holds the arcs in: that decides
the order of the degenerate triangles arc_split draws over each edge a cut crosses
(Backend::triangle while showDegenerate is set, i.e. in monosplitInS).

``monosplit_events(curves, sb, tb, cuts)``: ``curves`` the trim curves in call order as
(loop index, monotone pieces) -- the initial Bin after Subdivider::decompose /
monotonize -- the patch's breakpoints and the irregular s values; returns the triangles
(after vertex, new vertex, before vertex) and the slicing of the pieces in drawing
order, or raises NotReproduced where code not ported here would be needed (a t split
with intersections, ArcTdirSorter).  Arcs are rings of pwl point lists; REAL is float.
"""
import functools

import numpy as np

f32 = np.float32


class NotReproduced(Exception):
    """The split needs a part of libGLU not ported here."""


class Arc:
    """An Arc with its PwlArc points: tail() its first point, head() the next arc's."""
    __slots__ = ('pts', 'next', 'prev', 'itail', 'mark', 'bin', 'join')

    def __init__(self, pts):
        self.pts = list(pts)
        self.next = self.prev = self.bin = None
        self.itail = self.mark = self.join = False

    def tail(self):
        return self.pts[0]

    def head(self):
        return self.next.pts[0]


class Bin:
    """Bin: a list of arcs, addarc at the head, removearc from the head."""

    def __init__(self):
        self.arcs = []

    def add(self, arc):
        self.arcs.insert(0, arc)
        arc.bin = self

    def pop(self):
        if not self.arcs:
            return None
        arc = self.arcs.pop(0)
        arc.bin = None
        return arc

    def adopt(self):
        """Bin::adopt: each orphan goes after the first unmarked arc that follows it in
        its loop, in that arc's bin."""
        for arc in self.arcs:
            arc.mark = True
        while True:
            orphan = self.pop()
            if orphan is None:
                return
            parent = orphan.next
            while parent is not orphan:
                if not parent.mark:
                    if parent.bin is None:
                        raise NotReproduced('adopt into no bin')
                    b = parent.bin
                    b.arcs.insert(b.arcs.index(parent) + 1, orphan)
                    orphan.bin = b
                    orphan.mark = False
                    break
                parent = parent.next


def _after(arc, *new):
    """Link ``new`` arcs after ``arc`` in its loop."""
    nxt = arc.next
    prev = arc
    for a in new:
        prev.next, a.prev = a, prev
        prev = a
    prev.next, nxt.prev = nxt, prev


def _interp(l, r, p, val):
    """vert_interp: the point on l-r at coordinate p = val (l below val, r above)."""
    new = [None, None]
    new[p] = f32(val)
    if l[1 - p] != r[1 - p]:
        ratio = f32(f32(val - l[p]) / f32(r[p] - l[p]))
        new[1 - p] = f32(l[1 - p] + f32(ratio * f32(r[1 - p] - l[1 - p])))
    else:
        new[1 - p] = l[1 - p]
    return tuple(new)


def arc_split(jarc, p, val, direction, tris):
    """Subdivider::arc_split as in GLU 9.0 (JEB's version: an edge crossing splits the
    arc in two at an interpolated vertex, as a vertex on the line does; pwlarc_intersect's
    bisection): the triangle over the split edge, and 2."""
    v = jarc.pts
    n = len(v)
    # small: an index with the parameter below val, large: above (loc[0], loc[2])
    small, large = (0, n - 1) if direction else (n - 1, 0)
    while abs(large - small) > 1:
        mid = (small + large) // 2
        if v[mid][p] > val:
            large = mid
        elif v[mid][p] < val:
            small = mid
        else:
            _after(jarc, Arc(v[mid:]))
            jarc.pts = v[:mid + 1]
            return 2
    i, j = max(small, large), min(small, large)
    new = _interp(v[small], v[large], p, val)
    tris.append([v[i], new, v[j]])
    # (Mesa's version: one split into two arcs, which keeps rectangles is_rect's)
    _after(jarc, Arc([new] + v[i:]))
    jarc.pts = v[:j + 1] + [new]
    return 2


# ------------------------------------------------------------------------ ccw.cc
def _bbox(a, b, c, p):
    sa, sb, sc = a[p], b[p], c[p]
    if sa < sb:
        return -1 if sc <= sa else (1 if sb <= sc else 0)
    if sa > sb:
        return 1 if sc >= sa else (-1 if sb >= sc else 0)
    return 1 if sc > sa else (-1 if sb > sc else 0)


def _ccw(a, b, c):
    d = f32(f32(f32(a[0] * f32(b[1] - c[1])) + f32(b[0] * f32(c[1] - a[1])))
            + f32(c[0] * f32(a[1] - b[1])))
    if abs(float(d)) < 0.0001:
        return -1
    return 0 if d < 0.0 else 1


def _ccw_turn_s(j1, j2, right):
    """Subdivider::ccwTurn_sr (right) / ccwTurn_sl at the vertex j1 ends and j2 starts."""
    a, b = j1.pts, j2.pts
    i1, i2 = len(a) - 1, 0           # v1, v2; v1next = a[i1 - 1], v2next = b[i2 + 1]
    if a[i1][0] == a[i1 - 1][0] and b[i2][0] == b[i2 + 1][0]:
        return 0
    if right and (b[i2 + 1][0] < b[i2][0] or a[i1 - 1][0] < a[i1][0]):
        raise NotReproduced('ccwTurn_sr: arcs not to the right')
    if not right and (b[i2 + 1][0] > b[i2][0] or a[i1 - 1][0] > a[i1][0]):
        raise NotReproduced('ccwTurn_sl: arcs not to the left')
    if a[i1][1] < b[i2][1]:
        return 0 if right else 1
    if a[i1][1] > b[i2][1]:
        return 1 if right else 0
    while True:
        v1, v1n, v2, v2n = a[i1], a[i1 - 1], b[i2], b[i2 + 1]
        nearer = v1n[0] < v2n[0] if right else v1n[0] > v2n[0]
        farther = v1n[0] > v2n[0] if right else v1n[0] < v2n[0]
        if nearer:
            box = _bbox(v2, v2n, v1n, 1) if right else _bbox(v2n, v2, v1n, 1)
            if box == -1:
                return 0 if right else 1
            if box == 1:
                return 1 if right else 0
            sgn = _ccw(v1n, v2, v2n)
            if sgn != -1:
                return sgn
            i1 -= 1
            if i1 == 0:
                return 0
        elif farther:
            box = _bbox(v1, v1n, v2n, 1) if right else _bbox(v1n, v1, v2n, 1)
            if box == -1:
                return 1 if right else 0
            if box == 1:
                return 0 if right else 1
            sgn = _ccw(v1n, v1, v2n)
            if sgn != -1:
                return sgn
            i2 += 1
            if i2 == len(b) - 1:
                return 0
        else:
            if v1n[1] < v2n[1]:
                return 0 if right else 1
            if v1n[1] > v2n[1]:
                return 1 if right else 0
            i2 += 1
            if i2 == len(b) - 1:
                return 0


# ----------------------------------------------------------------- intersect.cc
def _classify(bins, inter, left, right, p, val):
    """classify_headonleft_s / _tailonleft_s / _headonright_s / _tailonright_s (p = 0)
    and the _t forms: each arc with an end on the line goes to its side or to the
    intersections by where its neighbour across that end lies (the turn there when on
    the same side; ccwTurn_tl / ccwTurn_tr are not ported)."""
    for b, side, itail in zip(bins, (left, left, right, right), (True, False, True, False)):
        is_left = side is left
        while (j := b.pop()) is not None:
            j.itail = itail
            a, c = (j.prev, j) if itail else (j, j.next)
            nb = a if itail else c
            d = (nb.tail() if itail else nb.head())[p] - val
            if d == 0.0:
                rises = nb.tail()[1 - p] > nb.head()[1 - p]
                out = (rises != is_left) if p == 0 else (rises == is_left)
            elif (d < 0.0) == is_left:
                if p:
                    raise NotReproduced('ccwTurn_t')
                out = _ccw_turn_s(a, c, not is_left)
            else:
                out = itail
            (side if out else inter).add(j)


def partition(bin_, p, val, tris):
    """Subdivider::partition: (left, intersections, right, unknown)."""
    left, inter, right, unknown = Bin(), Bin(), Bin(), Bin()
    hol, tol, hor, tor = Bin(), Bin(), Bin(), Bin()
    while (jarc := bin_.pop()) is not None:
        td, hd = jarc.tail()[p] - val, jarc.head()[p] - val
        if td > 0.0:
            if hd > 0.0:
                right.add(jarc)
            elif hd == 0.0:
                tor.add(jarc)
            else:
                case = arc_split(jarc, p, val, 0, tris)
                parts = [jarc, jarc.next]
                dest = {2: (tor, hol)}[case]
                for b, a in zip(dest, parts):
                    b.add(a)
        elif td == 0.0:
            (hor if hd > 0.0 else unknown if hd == 0.0 else hol).add(jarc)
        else:
            if hd > 0.0:
                case = arc_split(jarc, p, val, 1, tris)
                parts = [jarc, jarc.next]
                dest = {2: (tol, hor)}[case]
                for b, a in zip(dest, parts):
                    b.add(a)
            elif hd == 0.0:
                tol.add(jarc)
            else:
                left.add(jarc)
    _classify((hol, tol, hor, tor), inter, left, right, p, val)
    return left, inter, right, unknown


def _sdir_cmp(j1, j2):
    """ArcSdirSorter::qscmp: by t of the point on the cut, ties by the turn."""
    v1 = 0 if j1.itail else len(j1.pts) - 1
    v2 = 0 if j2.itail else len(j2.pts) - 1
    d = j1.pts[v1][1] - j2.pts[v2][1]
    if d < 0.0:
        return -1
    if d > 0.0:
        return 1
    if v1 == 0:
        if j2.tail()[0] < j1.tail()[0]:
            return 1 if _ccw_turn_s(j2, j1, False) else -1
        return -1 if _ccw_turn_s(j2, j1, True) else 1
    if j2.head()[0] < j1.head()[0]:
        return -1 if _ccw_turn_s(j1, j2, False) else 1
    return 1 if _ccw_turn_s(j1, j2, True) else -1


def split(bin_, p, val, tris):
    """Subdivider::split: (left bin, right bin)."""
    left, inter, right, unknown = partition(bin_, p, val, tris)
    arcs = []
    while (a := inter.pop()) is not None:
        arcs.append(a)
    if len(arcs) % 2:
        raise NotReproduced('odd intersections')
    if arcs and p == 1:
        raise NotReproduced('ArcTdirSorter')
    arcs.sort(key=functools.cmp_to_key(_sdir_cmp))
    for a, b in zip(arcs[::2], arcs[1::2]):
        # join_s
        a = a if a.itail else a.next
        b = b if b.itail else b.next
        s, t1, t2 = a.tail()[0], a.tail()[1], b.tail()[1]
        if t1 == t2:
            tmp = b.prev
            b.prev = a.prev
            a.prev = tmp
            b.prev.next = b
            a.prev.next = a
        else:
            up, down = Arc([(s, t1), (s, t2)]), Arc([(s, t2), (s, t1)])
            up.join = down.join = True
            up.next, down.next = b, a
            up.prev, down.prev = a.prev, b.prev
            down.next.prev = down
            up.next.prev = up
            down.prev.next = down
            up.prev.next = up
            left.add(up)
            right.add(down)
    for a in arcs:
        (left if a.head()[p] <= val and a.tail()[p] <= val else right).add(a)
    unknown.adopt()
    return left, right


def _loops(bin_):
    """Subdivider::render's slicing order: each loop at its first arc in the bin, as the
    list of its arcs: (points, whether a join along a cut, these by their end points
    only)."""
    seen, out = set(), []
    for arc in bin_.arcs:
        if id(arc) in seen:
            continue
        arcs, a = [], arc
        while True:
            seen.add(id(a))
            arcs.append((a.pts, a.join))
            a = a.next
            if a is arc:
                break
        out.append(arcs)
    return out


def monosplit_events(curves, sb, tb, cuts):
    """Subdivider::monosplitInS: in libGLU's order, ('tri', points) for each degenerate
    triangle a cut draws and ('leaf', k, loops) where the k-th piece between cuts is
    sliced, its loops' points in the order Subdivider::render slices them."""
    rings, head, stay = {}, [], []
    arcs = {}
    for k, (li, pieces) in enumerate(curves):
        for m, piece in enumerate(pieces):
            arcs[(k, m)] = a = Arc(piece)
            rings.setdefault(li, []).append(a)
    for ring in rings.values():
        for a, b in zip(ring, ring[1:] + ring[:1]):
            a.next, b.prev = b, a
    for k in range(len(curves) - 1, -1, -1):    # addArc: last curve first; monotonize
        n = len(curves[k][1])
        if n:
            stay.append(arcs[(k, 0)])
            head += [arcs[(k, m)] for m in range(1, n)]
    bin_ = Bin()
    for a in reversed(list(reversed(head)) + stay):
        bin_.add(a)
    ignore = []
    # splitInS / splitInT at the patch's breakpoints (one patch: its sides)
    bin_ = split(bin_, 0, sb[1], ignore)[0]
    bin_ = split(bin_, 0, sb[0], ignore)[1]
    bin_ = split(bin_, 1, tb[1], ignore)[0]
    bin_ = split(bin_, 1, tb[0], ignore)[1]
    if ignore:
        raise NotReproduced('a loop across the patch sides')
    events = []

    def mono(b, start, end):
        if not b.arcs:
            return
        if start == end:
            events.append(('leaf', start, _loops(b)))
            return
        i = start + (end - start) // 2
        tris = []
        lo, hi = split(b, 0, cuts[i], tris)
        events.extend(('tri', t) for t in tris)
        mono(lo, start, i)
        mono(hi, i + 1, end)
    mono(bin_, 0, len(cuts))
    return events
