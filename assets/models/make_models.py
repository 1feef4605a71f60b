#!/usr/bin/env python3
"""make_models: writes the glidesim vehicle models (Wavefront OBJ) drawn by
the renderer. Run from anywhere; writes next to this script.

Frame of every model: body axes x forward, y starboard, z down (metres), the
same axes the simulation uses for the bodies. Parts that move (foils, rudder)
are separate files with their pivot at the origin, so the renderer can pose
them at the simulated angles.

  float_hull.obj   surfboard-like float hull, 2.1 x 0.6 m, 0.16 m deep;
                   origin at the keel (bottom centre)
  float_deck.obj   solar-panel deck and mast on the float
  glider_frame.obj glider frame 1.9 x 0.4 m: rails, cross members, spine,
                   nose, tow strut; origin at the frame centre
  glider_foil.obj  one foil (NACA 0012-like, chord 0.25 m, span 0.45 m),
                   pivot at the quarter chord, spanning +y
  glider_rudder.obj rudder (chord 0.2 m, height 0.175 m), pivot at its
                   leading edge, hanging down (+z) and trailing aft (-x)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Mesh:
    def __init__(self):
        self.v = []   # positions
        self.f = []   # (i, j, k, smooth)

    def add_vertex(self, p):
        self.v.append(tuple(float(c) for c in p))
        return len(self.v) - 1

    def tri(self, a, b, c, smooth=True):
        self.f.append((a, b, c, smooth))

    def quad(self, a, b, c, d, smooth=True):
        self.tri(a, b, c, smooth)
        self.tri(a, c, d, smooth)

    def box(self, lo, hi):
        """Axis-aligned box, flat shaded."""
        x0, y0, z0 = lo
        x1, y1, z1 = hi
        c = [self.add_vertex((x, y, z)) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
        # index = 4*ix + 2*iy + iz
        faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        for a, b, cc, d in faces:
            self.quad(c[a], c[b], c[cc], c[d], smooth=False)

    def cylinder(self, p0, p1, r, n=12):
        """Cylinder between two points, smooth sides, flat caps."""
        ax = [p1[i] - p0[i] for i in range(3)]
        ln = math.sqrt(sum(a * a for a in ax))
        ax = [a / ln for a in ax]
        ref = (0, 0, 1) if abs(ax[2]) < 0.9 else (1, 0, 0)
        u = cross(ax, ref)
        u = norm(u)
        w = cross(ax, u)
        ring0, ring1 = [], []
        for k in range(n):
            t = 2 * math.pi * k / n
            off = [r * (math.cos(t) * u[i] + math.sin(t) * w[i]) for i in range(3)]
            ring0.append(self.add_vertex([p0[i] + off[i] for i in range(3)]))
            ring1.append(self.add_vertex([p1[i] + off[i] for i in range(3)]))
        for k in range(n):
            k2 = (k + 1) % n
            self.quad(ring0[k], ring0[k2], ring1[k2], ring1[k])
        c0 = self.add_vertex(p0)
        c1 = self.add_vertex(p1)
        for k in range(n):
            k2 = (k + 1) % n
            self.tri(c0, ring0[k2], ring0[k], smooth=False)
            self.tri(c1, ring1[k], ring1[k2], smooth=False)

    def loft(self, rings, closed_ends=True):
        """Smooth surface through rings of equal length (each a closed loop)."""
        ids = [[self.add_vertex(p) for p in ring] for ring in rings]
        m = len(rings[0])
        for a, b in zip(ids, ids[1:]):
            for k in range(m):
                k2 = (k + 1) % m
                self.quad(a[k], a[k2], b[k2], b[k])
        if closed_ends:
            for ring, sign in ((rings[0], 1), (rings[-1], -1)):
                c = [sum(p[i] for p in ring) / m for i in range(3)]
                ci = self.add_vertex(c)
                r = [self.add_vertex(p) for p in ring]
                for k in range(m):
                    k2 = (k + 1) % m
                    if sign > 0:
                        self.tri(ci, r[k2], r[k], smooth=False)
                    else:
                        self.tri(ci, r[k], r[k2], smooth=False)

    def write(self, name, comment):
        # normals: smooth faces share averaged vertex normals, flat faces get their own
        acc = [[0.0, 0.0, 0.0] for _ in self.v]
        face_n = []
        for a, b, c, smooth in self.f:
            n = cross(sub(self.v[b], self.v[a]), sub(self.v[c], self.v[a]))
            face_n.append(n)
            if smooth:
                for i in (a, b, c):
                    for j in range(3):
                        acc[i][j] += n[j]
        normals, fidx = [], []
        vn_of = {}
        for (a, b, c, smooth), n in zip(self.f, face_n):
            idx = []
            for i in (a, b, c):
                nn = norm(acc[i]) if smooth else norm(n)
                key = (i, smooth) if smooth else None
                if key is not None and key in vn_of:
                    idx.append(vn_of[key])
                    continue
                normals.append(nn)
                if key is not None:
                    vn_of[key] = len(normals)
                idx.append(len(normals))
            fidx.append(idx)
        path = os.path.join(HERE, name)
        with open(path, "w") as f:
            f.write("# %s (glidesim, made by make_models.py)\n" % name)
            f.write("# %s\n# axes: x forward, y starboard, z down; metres\n" % comment)
            for p in self.v:
                f.write("v %.5f %.5f %.5f\n" % p)
            for n in normals:
                f.write("vn %.5f %.5f %.5f\n" % tuple(n))
            for (a, b, c, _), (na, nb, nc) in zip(self.f, fidx):
                f.write("f %d//%d %d//%d %d//%d\n" % (a + 1, na, b + 1, nb, c + 1, nc))


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    ln = math.sqrt(sum(x * x for x in a)) or 1.0
    return [x / ln for x in a]


def float_hull():
    """Surfboard plan form: rounded pointed nose, broad tail; domed deck;
    flat bottom with nose rocker."""
    L, B, D = 2.1, 0.6, 0.16
    m = Mesh()
    rings = []
    nx, nr = 40, 24
    for i in range(nx + 1):
        u = -1.0 + 2.0 * i / nx            # -1 tail, +1 nose
        u = max(-0.995, min(0.995, u))
        x = 0.5 * L * u
        if u >= 0:
            hw = 0.5 * B * (1.0 - u ** 2.4) ** 0.55
        else:
            hw = 0.5 * B * (1.0 - abs(u) ** 5) ** 0.35
        hw = max(hw, 0.01)
        rocker = 0.07 * max(0.0, u - 0.45) ** 2 / 0.3025
        z_bot = -rocker                   # up is -z
        z_top = -D * (0.55 + 0.45 * math.sqrt(max(0.0, 1 - u * u)))
        zc, hz = 0.5 * (z_bot + z_top), 0.5 * (z_bot - z_top)
        ring = []
        for k in range(nr):
            t = 2 * math.pi * k / nr
            c, s = math.cos(t), math.sin(t)
            # superellipse section: boxy rails, rounded edges
            y = hw * math.copysign(abs(c) ** 0.45, c)
            z = zc + hz * math.copysign(abs(s) ** 0.7, s)
            ring.append((x, y, z))
        rings.append(ring)
    m.loft(rings)
    m.write("float_hull.obj", "surfboard-like float hull 2.1 x 0.6 x 0.16 m, origin at the keel")


def float_deck():
    m = Mesh()
    # two solar panels slightly proud of the deck, and an antenna mast
    m.box((0.05, -0.2, -0.168), (0.7, 0.2, -0.155))
    m.box((-0.75, -0.2, -0.168), (-0.1, 0.2, -0.155))
    m.cylinder((-0.85, 0.0, -0.15), (-0.85, 0.0, -0.75), 0.012, 8)
    m.box((-0.88, -0.03, -0.80), (-0.82, 0.03, -0.74))
    m.write("float_deck.obj", "solar panels and mast of the float")


def glider_frame():
    m = Mesh()
    Lf, W = 1.9, 0.4
    for y in (-W / 2, W / 2):
        m.box((-Lf / 2, y - 0.02, -0.03), (Lf / 2, y + 0.02, 0.03))        # side rails
    for x in (-0.9, -0.3, 0.3, 0.9):
        m.box((x - 0.02, -W / 2, -0.02), (x + 0.02, W / 2, 0.02))          # cross members
    # central spine with a rounded nose fairing
    rings = []
    for i in range(17):
        u = i / 16.0
        x = -0.95 + 2.0 * u
        r = 0.06 * max(0.0, 1.0 - ((u - 0.85) / 0.15) ** 2) ** 0.5 if u > 0.85 else 0.06
        r = max(r, 0.008)
        rings.append([(x, r * math.cos(2 * math.pi * k / 12), -0.02 + r * math.sin(2 * math.pi * k / 12))
                      for k in range(12)])
    m.loft(rings)
    # tow strut and the umbilical clamp on top
    m.box((0.15, -0.015, -0.32), (0.35, 0.015, -0.03))
    m.cylinder((0.25, -0.04, -0.33), (0.25, 0.04, -0.33), 0.03, 10)
    # rudder post at the stern
    m.box((-1.0, -0.015, -0.03), (-0.93, 0.015, 0.06))
    m.write("glider_frame.obj", "glider frame 1.9 x 0.4 m, origin at the frame centre")


def naca0012(xc):
    return 0.6 * (0.2969 * math.sqrt(xc) - 0.1260 * xc - 0.3516 * xc ** 2
                  + 0.2843 * xc ** 3 - 0.1036 * xc ** 4)


def foil_section(chord, pivot, n=16):
    """Closed NACA0012 outline in (x, z), leading edge forward (+x), pivot at
    `pivot` chords behind the leading edge."""
    pts = []
    for k in range(n):
        b = math.pi * k / (n - 1)
        xc = 0.5 * (1 - math.cos(b))
        pts.append((xc, naca0012(xc)))
    outline = [(p[0], -p[1]) for p in pts] + [(p[0], p[1]) for p in reversed(pts[1:-1])]
    return [((pivot - xc) * chord, t * chord) for xc, t in outline]


def glider_foil():
    m = Mesh()
    chord, span = 0.25, 0.45
    sec = foil_section(chord, 0.25)
    rings = [[(x, y, z) for x, z in sec] for y in (0.0, span)]
    m.loft(rings)
    m.write("glider_foil.obj", "one foil, chord 0.25 m, span 0.45 m (+y), pivot at the quarter chord")


def glider_rudder():
    m = Mesh()
    chord, height = 0.2, 0.175
    sec = foil_section(chord, 0.0)
    # section in the x-y plane, extruded down (+z)
    rings = [[(x, t, z) for x, t in sec] for z in (0.0, height)]
    m.loft(rings)
    m.write("glider_rudder.obj", "rudder, chord 0.2 m, height 0.175 m, pivot at the leading edge")


if __name__ == "__main__":
    float_hull()
    float_deck()
    glider_frame()
    glider_foil()
    glider_rudder()
