#!/usr/bin/env python3
# A terrain height field as an OBJ of v and f lines only (bench/obj_parse.sh,
# bench/plain_peers.sh): N x N quads, 2 N^2 triangles.
#   python3 bench/make_terrain_obj.py OUT.obj N      (708: 1,002,528 triangles)
import math, sys
out, n = sys.argv[1], int(sys.argv[2])
with open(out, "w") as f:
    f.write("# texkit bench: a terrain of %d triangles\n" % (2 * n * n))
    for j in range(n + 1):
        for i in range(n + 1):
            x, z = i / n * 10 - 5, j / n * 10 - 5
            y = 0.3 * math.sin(1.7 * x) * math.cos(1.3 * z) + 0.1 * math.sin(5.1 * x + 3.7 * z)
            f.write("v %.6f %.6f %.6f\n" % (x, y, z))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            b, c = a + 1, a + n + 1
            f.write("f %d %d %d\nf %d %d %d\n" % (a, c, b, b, c, c + 1))
