#!/usr/bin/env python3
"""Writes sphere.off: an icosphere (each icosahedron face split into n x n triangles, projected on the
sphere), the hole of the sphere_in_box case. Triangles face outwards (rebay reorients holes itself).

    python3 make_sphere.py [n] [radius]      (defaults: 8, 0.5; centre at the origin)
"""
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 8
radius = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
phi = 0.5 * (1.0 + math.sqrt(5.0))
ico = []
for s in (-1.0, 1.0):
    for t in (-1.0, 1.0):
        ico += [(0.0, s, t * phi), (s, t * phi, 0.0), (t * phi, 0.0, s)]


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def adjacent(i, j): return abs(math.dist(ico[i], ico[j]) - 2.0) < 1e-9


faces = []
for i in range(12):
    for j in range(i + 1, 12):
        for k in range(j + 1, 12):
            if adjacent(i, j) and adjacent(j, k) and adjacent(i, k):
                centre = tuple(a + b + c for a, b, c in zip(ico[i], ico[j], ico[k]))
                outward = dot(cross(sub(ico[j], ico[i]), sub(ico[k], ico[i])), centre) > 0
                faces.append((i, j, k) if outward else (i, k, j))

points, ids, triangles = [], {}, []


def point(f, i, j):
    # Keyed by the integer weights on the icosahedron's vertices: points on shared edges once.
    key = tuple(sorted((v, w) for v, w in zip(f, (n - i - j, i, j)) if w > 0))
    if key not in ids:
        x = [sum(w * ico[v][c] for v, w in key) for c in range(3)]
        norm = math.sqrt(dot(x, x))
        ids[key] = len(points)
        points.append(tuple(radius * c / norm for c in x))
    return ids[key]


for f in faces:
    for i in range(n):
        for j in range(n - i):
            triangles.append((point(f, i, j), point(f, i + 1, j), point(f, i, j + 1)))
            if i + j + 2 <= n:
                triangles.append((point(f, i + 1, j), point(f, i + 1, j + 1), point(f, i, j + 1)))

with open("sphere.off", "w") as out:
    out.write("OFF\n# icosphere n = %d, radius = %r (make_sphere.py)\n%d %d 0\n" % (n, radius, len(points), len(triangles)))
    for p in points:
        out.write("%.17g %.17g %.17g\n" % p)
    for t in triangles:
        out.write("3 %d %d %d\n" % t)
