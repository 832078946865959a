#!/usr/bin/env python3
"""Writes a UV sphere OBJ (positions, texture coordinates, normals) with
2 * NU * NV triangles: bench/make_sphere_obj.py OUT.obj NU NV."""
import math
import sys

out, nu, nv = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
with open(out, "w") as f:
    f.write("# texkit bench: a UV sphere of %d triangles\n" % (2 * nu * nv))
    for j in range(nv + 1):
        lat = math.pi * (j / nv - 0.5)
        for i in range(nu + 1):
            lon = 2 * math.pi * i / nu
            x, y, z = math.sin(lon) * math.cos(lat), math.sin(lat), math.cos(lon) * math.cos(lat)
            f.write("v %.6f %.6f %.6f\nvt %.6f %.6f\nvn %.6f %.6f %.6f\n" % (x, y, z, i / nu, j / nv, x, y, z))
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i + 1
            b, c = a + 1, a + nu + 1
            d = c + 1
            f.write("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a, a, a, b, b, b, d, d, d))
            f.write("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a, a, a, d, d, d, c, c, c))
