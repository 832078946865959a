# Tessellates Newell's teapot (teapot.bpt) into a Wavefront OBJ on stdout:
#   awk -v n=8 -f teapot.awk teapot.bpt > teapot.obj
# Each bicubic Bezier patch is evaluated on an (n+1) x (n+1) grid of its
# (u, v), two triangles a cell, with the exact normal of the surface
# (-dP/du x dP/dv, outward; where a patch's edge shrinks to a point, as at
# the top of the lid and the middle of the bottom, the normal a little way
# in) and (s, t) = (v, 1 - u) for texture coordinates. Points, normals and
# coordinates that print the same are written once, so the patches share
# the points of their common edges (which evaluate to the same numbers) and
# the mesh is watertight. The model stays z-up, 3.15 units tall; a scene
# turns it y-up with "rotate": [-90, 0, 0].
BEGIN { FS = ","; if (n == "") n = 8; read_patches = read_points = 0 }
/^#/ || NF == 0 { next }
stage == 0 { npatches = $1; stage = 1; next }
stage == 1 {
    for (k = 1; k <= 16; k++) patch[read_patches, k - 1] = $k
    if (++read_patches == npatches) stage = 2
    next
}
stage == 2 { npoints = $1; stage = 3; next }
stage == 3 { ++read_points; px[read_points] = $1; py[read_points] = $2; pz[read_points] = $3; next }

# The Bernstein weights of degree 3 at t, B[k], and their derivatives, D[k]
# (B_k(t) = C(3,k) t^k (1-t)^(3-k)), into the global arrays named by which.
function bernstein(t, which) {
    W[which, 0] = (1 - t) * (1 - t) * (1 - t); W[which, 1] = 3 * t * (1 - t) * (1 - t)
    W[which, 2] = 3 * t * t * (1 - t); W[which, 3] = t * t * t
    D[which, 0] = -3 * (1 - t) * (1 - t); D[which, 1] = 3 * (1 - t) * (1 - t) - 6 * t * (1 - t)
    D[which, 2] = 6 * t * (1 - t) - 3 * t * t; D[which, 3] = 3 * t * t
}
# The point P (PX, PY, PZ) of patch p at (u, v), and its partial derivatives
# dP/du (UX..) and dP/dv (VX..).
function evaluate(p, u, v,    i, j, k, a, b, c) {
    bernstein(u, "u"); bernstein(v, "v")
    PX = PY = PZ = UX = UY = UZ = VX = VY = VZ = 0
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            k = patch[p, 4 * i + j]
            a = W["u", i] * W["v", j]; b = D["u", i] * W["v", j]; c = W["u", i] * D["v", j]
            PX += a * px[k]; PY += a * py[k]; PZ += a * pz[k]
            UX += b * px[k]; UY += b * py[k]; UZ += b * pz[k]
            VX += c * px[k]; VY += c * py[k]; VZ += c * pz[k]
        }
}
# The outward unit normal at (u, v), as NX, NY, NZ; 0 when it vanishes.
function normal_at(p, u, v,    len) {
    evaluate(p, u, v)
    NX = VY * UZ - VZ * UY; NY = VZ * UX - VX * UZ; NZ = VX * UY - VY * UX
    len = sqrt(NX * NX + NY * NY + NZ * NZ)
    if (len < 1e-9) return 0
    NX /= len; NY /= len; NZ /= len
    return 1
}
# The index of line in table (v, vn or vt), writing it the first time.
function index_of(kind, line) {
    if (!((kind, line) in seen)) {
        seen[kind, line] = ++count[kind]
        print kind " " line
    }
    return seen[kind, line]
}

END {
    if (read_patches != npatches || read_points != npoints || npoints == 0) {
        print "teapot.awk: " FILENAME ": expected " npatches " patches and " npoints " points" > "/dev/stderr"
        exit 1
    }
    print "# Newell's teapot (1975): " npatches " Bezier patches, " n " x " n " cells each (teapot.awk)"
    for (p = 0; p < npatches; p++) {
        for (i = 0; i <= n; i++)
            for (j = 0; j <= n; j++) {
                u = i / n; v = j / n
                if (!normal_at(p, u, v))  # a degenerate edge: the normal just inside
                    normal_at(p, u + (u < 0.5 ? 1e-3 : -1e-3), v + (v < 0.5 ? 1e-3 : -1e-3))
                vn = index_of("vn", sprintf("%.6f %.6f %.6f", NX, NY, NZ))
                evaluate(p, u, v)
                pv = index_of("v", sprintf("%.6f %.6f %.6f", PX, PY, PZ))
                vt = index_of("vt", sprintf("%.6f %.6f", v, 1 - u))
                corner[i, j] = pv "/" vt "/" vn
            }
        # Each cell: (i-1, j-1) (i-1, j) (i, j) and (i-1, j-1) (i, j) (i, j-1),
        # counter-clockwise seen from outside. A triangle that the
        # degenerate edge collapses (two corners the same point) is left out.
        for (i = 1; i <= n; i++)
            for (j = 1; j <= n; j++) {
                face(corner[i - 1, j - 1], corner[i - 1, j], corner[i, j])
                face(corner[i - 1, j - 1], corner[i, j], corner[i, j - 1])
            }
    }
}
function face(a, b, c,    pa, pb, pc) {
    pa = a; sub(/\/.*/, "", pa); pb = b; sub(/\/.*/, "", pb); pc = c; sub(/\/.*/, "", pc)
    if (pa != pb && pb != pc && pa != pc)
        print "f " a " " b " " c
}
