#include "texkit/env/envmap.h"
#include "texkit/io/udim.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double fast_atan2(double y, double x) {
    // Abramowitz & Stegun 4.4.49: atan(z) = z (1 + a2 z^2 + ... + a16 z^16)
    // on [0, 1], |error| <= 2e-8; other octants by symmetry.
    const double ax = std::abs(x), ay = std::abs(y);
    const double big = std::max(ax, ay), small = std::min(ax, ay);
    if (big == 0.0)
        return 0.0;
    const double z = small / big, z2 = z * z;
    double p = 0.0028662257;
    p = p * z2 - 0.0161657367;
    p = p * z2 + 0.0429096138;
    p = p * z2 - 0.0752896400;
    p = p * z2 + 0.1065626393;
    p = p * z2 - 0.1420889944;
    p = p * z2 + 0.1999355085;
    p = p * z2 - 0.3333314528;
    double a = z * (1.0 + p * z2);
    if (ay > ax)
        a = kPi / 2 - a;
    if (x < 0)
        a = kPi - a;
    return y < 0 ? -a : a;
}

Imath::V2d sphere_st(const Imath::V3d& r0) {
    const Imath::V3d r = r0.normalized();
    const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    if (m == 0.0)
        return {1.0, 0.5};  // straight behind: any point of the rim; pick +x's side
    return {r.x / m + 0.5, r.y / m + 0.5};
}

bool sphere_direction(double s, double t, Imath::V3d& dir) {
    const double x = 2.0 * s - 1.0, y = 2.0 * t - 1.0;
    const double rr = x * x + y * y;
    if (rr > 1.0) {
        dir = {0.0, 0.0, -1.0};
        return false;
    }
    // N = (x, y, z) on the ball; R = V - 2 N (N.V) with V = (0, 0, -1).
    const double z = std::sqrt(std::max(0.0, 1.0 - rr));
    dir = {2.0 * z * x, 2.0 * z * y, 2.0 * z * z - 1.0};
    return true;
}

Imath::V2d latlong_pixel(const Imath::V3d& dir, int w, int h) {
    const double r = std::sqrt(dir.z * dir.z + dir.x * dir.x);
    const double lat = fast_atan2(dir.y, r);
    const double lon = fast_atan2(dir.x, dir.z);
    const double u = lon / (-2.0 * kPi) + 0.5, v = lat / -kPi + 0.5;
    return {u * double(w - 1), v * double(h - 1)};
}

Imath::V3d latlong_direction(const Imath::V2d& p, int w, int h) {
    const double lat = h > 1 ? -kPi * (p.y / double(h - 1) - 0.5) : 0.0;
    const double lon = w > 1 ? -2.0 * kPi * (p.x / double(w - 1) - 0.5) : 0.0;
    return {std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)};
}

void cube_face_position(const Imath::V3d& d, int size, CubeFace& face, Imath::V2d& pos) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    const double n = double(size - 1);
    if (ax >= ay && ax >= az) {
        if (ax == 0) {
            face = CubeFace::PosX;
            pos = {0, 0};
            return;
        }
        pos = {(d.y / ax + 1) / 2 * n, (d.z / ax + 1) / 2 * n};
        face = d.x > 0 ? CubeFace::PosX : CubeFace::NegX;
    } else if (ay >= az) {
        pos = {(d.x / ay + 1) / 2 * n, (d.z / ay + 1) / 2 * n};
        face = d.y > 0 ? CubeFace::PosY : CubeFace::NegY;
    } else {
        pos = {(d.x / az + 1) / 2 * n, (d.y / az + 1) / 2 * n};
        face = d.z > 0 ? CubeFace::PosZ : CubeFace::NegZ;
    }
}

Imath::V3d cube_direction(CubeFace face, const Imath::V2d& pif, int size) {
    const Imath::V2d p = size > 1 ? Imath::V2d(pif.x / (size - 1) * 2 - 1, pif.y / (size - 1) * 2 - 1)
                                  : Imath::V2d(0, 0);
    switch (face) {
    case CubeFace::PosX: return {1, p.x, p.y};
    case CubeFace::NegX: return {-1, p.x, p.y};
    case CubeFace::PosY: return {p.x, 1, p.y};
    case CubeFace::NegY: return {p.x, -1, p.y};
    case CubeFace::PosZ: return {p.x, p.y, 1};
    case CubeFace::NegZ: return {p.x, p.y, -1};
    }
    return {1, 0, 0};
}

Imath::V2d cube_pixel(CubeFace face, const Imath::V2d& p, int size) {
    const double x0 = 0, x1 = size - 1;
    const double y0 = double(int(face) * size), y1 = y0 + size - 1;
    switch (face) {
    case CubeFace::PosX: return {x0 + p.y, y1 - p.x};
    case CubeFace::NegX: return {x1 - p.y, y1 - p.x};
    case CubeFace::PosY: return {x0 + p.x, y1 - p.y};
    case CubeFace::NegY: return {x0 + p.x, y0 + p.y};
    case CubeFace::PosZ: return {x1 - p.x, y1 - p.y};
    case CubeFace::NegZ: return {x0 + p.x, y1 - p.y};
    }
    return {0, 0};
}

void cube_face_of_pixel(const Imath::V2d& px, int size, CubeFace& face, Imath::V2d& p) {
    const int f = std::clamp(int(std::floor((px.y + 0.5) / size)), 0, 5);
    face = CubeFace(f);
    const double x0 = 0, x1 = size - 1;
    const double y0 = double(f * size), y1 = y0 + size - 1;
    switch (face) {
    case CubeFace::PosX: p = {y1 - px.y, px.x - x0}; break;
    case CubeFace::NegX: p = {y1 - px.y, x1 - px.x}; break;
    case CubeFace::PosY: p = {px.x - x0, y1 - px.y}; break;
    case CubeFace::NegY: p = {px.x - x0, px.y - y0}; break;
    case CubeFace::PosZ: p = {x1 - px.x, y1 - px.y}; break;
    case CubeFace::NegZ: p = {px.x - x0, y1 - px.y}; break;
    }
}

CrossCell cross_cell(CrossLayout layout, CubeFace face) {
    switch (face) {
    case CubeFace::PosY: return {1, 0, false};
    case CubeFace::NegX: return {0, 1, false};
    case CubeFace::NegZ: return {1, 1, false};
    case CubeFace::PosX: return {2, 1, false};
    case CubeFace::NegY: return {1, 2, false};
    case CubeFace::PosZ:
        return layout == CrossLayout::Horizontal ? CrossCell{3, 1, false} : CrossCell{1, 3, true};
    }
    return {};
}

int cross_columns(CrossLayout layout) { return layout == CrossLayout::Horizontal ? 4 : 3; }
int cross_rows(CrossLayout layout) { return layout == CrossLayout::Horizontal ? 3 : 4; }

void cube_face_affine(CubeFace f, int n, Imath::V3d& origin, Imath::V3d& du, Imath::V3d& dv) {
    auto dir = [&](double mx, double my) {
        CubeFace face;
        Imath::V2d pos;
        cube_face_of_pixel(Imath::V2d(mx, my + int(f) * n), n, face, pos);
        return cube_direction(face, pos, n);
    };
    origin = dir(0, 0);
    du = dir(1, 0) - origin;
    dv = dir(0, 1) - origin;
}

std::vector<std::string> cube_face_files(const std::string& pattern) {
    std::vector<std::string> files;
    for (const auto& w : kCubeFaceWords) {
        std::string name = pattern;
        for (size_t at = name.find('%'); at != std::string::npos; at = name.find('%', at + 2))
            name.replace(at, 1, w.word);
        files.push_back(name);
    }
    return files;
}

std::vector<std::string> files_of_name(const std::string& name) {
    if (is_udim_pattern(name)) {
        std::vector<std::string> files;
        try {
            for (const UdimTile& t : find_udim_tiles(name))
                files.push_back(t.path);
        } catch (const Error&) {
            return {name};  // no tile: the name itself, which a check finds missing
        }
        return files;
    }
    return is_face_pattern(name) ? cube_face_files(name) : std::vector<std::string>{name};
}

}  // namespace texkit
