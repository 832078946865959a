// Four lanes of doubles, for the stages that do the same arithmetic on
// several fragments at once (shading.h's interpolation).
//
// D4 is GCC's and Clang's vector extension (double x 4: two SSE2 registers
// on baseline x86-64, one AVX register where the target has it, NEON pairs
// on ARM) where the compiler has it and TEXKIT_SIMD is not 0, else Scalar4,
// a plain array: both do every operation lane by lane in IEEE double, so
// the results are the same bits (tests/unit/test_simd.cpp). Only the
// arithmetic written here is allowed: no fused multiply-add, no
// reassociation.
#pragma once

#ifndef TEXKIT_SIMD
#define TEXKIT_SIMD 1
#endif

namespace texkit::simd {

inline constexpr int kLanes = 4;

// The portable path: an array, lane by lane.
struct Scalar4 {
    double v[kLanes];

    Scalar4() : v{0, 0, 0, 0} {}
    Scalar4(double x) : v{x, x, x, x} {}  // broadcast
    static Scalar4 load(const double* p) {
        Scalar4 r;
        for (int i = 0; i < kLanes; ++i)
            r.v[i] = p[i];
        return r;
    }
    double operator[](int i) const { return v[i]; }
    void set(int i, double x) { v[i] = x; }
#define TEXKIT_SCALAR4_OP(op)                                   \
    friend Scalar4 operator op(const Scalar4& a, const Scalar4& b) { \
        Scalar4 r;                                              \
        for (int i = 0; i < kLanes; ++i)                        \
            r.v[i] = a.v[i] op b.v[i];                          \
        return r;                                               \
    }
    TEXKIT_SCALAR4_OP(+)
    TEXKIT_SCALAR4_OP(-)
    TEXKIT_SCALAR4_OP(*)
    TEXKIT_SCALAR4_OP(/)
#undef TEXKIT_SCALAR4_OP
    Scalar4& operator+=(const Scalar4& b) { return *this = *this + b; }
};

#if defined(__GNUC__)
#define TEXKIT_HAS_VECTOR4 1
// The compiler's vector extension. Clang warns that passing a 32-byte vector
// by value changes the ABI without AVX (-Wpsabi): every function here is
// inline, compiled with the same flags as its caller, so no call crosses an
// ABI boundary.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wpsabi"
#endif
struct Vector4 {
    typedef double Raw __attribute__((vector_size(kLanes * sizeof(double))));
    Raw v;

    Vector4() : v{0, 0, 0, 0} {}
    Vector4(double x) : v{x, x, x, x} {}  // broadcast
    Vector4(Raw r) : v(r) {}
    static Vector4 load(const double* p) { return Raw{p[0], p[1], p[2], p[3]}; }
    double operator[](int i) const { return v[i]; }
    void set(int i, double x) { v[i] = x; }
    friend Vector4 operator+(const Vector4& a, const Vector4& b) { return a.v + b.v; }
    friend Vector4 operator-(const Vector4& a, const Vector4& b) { return a.v - b.v; }
    friend Vector4 operator*(const Vector4& a, const Vector4& b) { return a.v * b.v; }
    friend Vector4 operator/(const Vector4& a, const Vector4& b) { return a.v / b.v; }
    Vector4& operator+=(const Vector4& b) { return *this = *this + b; }
};
#if defined(__clang__)
#pragma clang diagnostic pop
#endif
#else
#define TEXKIT_HAS_VECTOR4 0
#endif

#if TEXKIT_SIMD && TEXKIT_HAS_VECTOR4
using D4 = Vector4;
#else
using D4 = Scalar4;
#endif

}  // namespace texkit::simd
