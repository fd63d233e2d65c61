#pragma once
// Short vectors for the CPU backend's inner loops, as GCC/Clang vector extensions: one source for SSE2,
// AVX2 (see cpu_raster.cpp's dispatch), NEON, or plain scalar code. Masks are lanes of all ones or 0.
#include <cstdint>
#include <cstring>

// Eight lanes are used only inside AVX2 code (cpu_raster.cpp), never passed between translation units,
// so GCC's note that a non-AVX build passes them differently does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sg::cpu {

// N lanes of float, int32 and uint32. Spelled out per width: GCC ignores vector_size on a typedef that
// depends on a template parameter.
template <int N> struct Lanes;
#define SG_LANES(N)                                                                                          \
    template <> struct Lanes<N> {                                                                            \
        typedef float f __attribute__((vector_size(4 * N)));                                                 \
        typedef int32_t i __attribute__((vector_size(4 * N)));                                               \
        typedef uint32_t u __attribute__((vector_size(4 * N)));                                              \
        static i index() {                                                                                   \
            i v;                                                                                             \
            for (int k = 0; k < N; ++k)                                                                      \
                v[k] = k;                                                                                    \
            return v;                                                                                        \
        }                                                                                                    \
    };
SG_LANES(4)
SG_LANES(8)
#undef SG_LANES

using f4 = Lanes<4>::f;
using i4 = Lanes<4>::i;
using u4 = Lanes<4>::u;

template <class V> inline V load(const void* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <class V> inline void store(void* p, V v) {
    std::memcpy(p, &v, sizeof v);
}

// Lane-wise nearer() of cpu_target.h on depth bits: an unsigned compare of bits - 1.
template <class U> inline auto nearer_lanes(U candidate, U current) {
    return (candidate - 1u) < (current - 1u);
}

} // namespace sg::cpu

#pragma GCC diagnostic pop
