#pragma once
// Four-lane vectors for the CPU backend's inner loops, as GCC/Clang vector extensions: SSE2 on x86-64,
// NEON on ARM, plain scalar code elsewhere, with one source. Masks are lanes of all ones (true) or 0.
#include <cstdint>
#include <cstring>

namespace sg::cpu {

typedef float f4 __attribute__((vector_size(16)));
typedef int32_t i4 __attribute__((vector_size(16)));
typedef uint32_t u4 __attribute__((vector_size(16)));

inline const i4 kLane = {0, 1, 2, 3};

inline u4 load_u4(const void* p) {
    u4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store_u4(void* p, u4 v) {
    std::memcpy(p, &v, sizeof v);
}

// Bitmask of the lanes whose mask is set (bit k = lane k).
inline unsigned bits(i4 m) {
#if defined(__SSE2__)
    return unsigned(__builtin_ia32_movmskps((f4)m));
#else
    return unsigned(m[0] & 1) | unsigned(m[1] & 1) << 1 | unsigned(m[2] & 1) << 2 | unsigned(m[3] & 1) << 3;
#endif
}

// Lane-wise "candidate is nearer" for depth bits (see nearer() in cpu_target.h): an unsigned compare
// of bits - 1, done as a signed compare after flipping the sign bit (SSE2 has no unsigned compare).
inline i4 nearer4(u4 candidate, u4 current) {
    const u4 flip = u4{} + 0x80000000u;
    return (i4)((candidate - 1u) ^ flip) < (i4)((current - 1u) ^ flip);
}

// Writes rgb into the pixel at p when `keep`, without a branch: a 4-byte read-modify-write that leaves
// the following byte (the next pixel's red, which the caller owns) as it was.
inline void put_rgb_if(uint8_t* p, uint32_t rgb, bool keep) {
    uint32_t cur;
    std::memcpy(&cur, p, 4);
    const uint32_t next = (cur & 0xff000000u) | rgb;
    cur = keep ? next : cur;
    std::memcpy(p, &cur, 4);
}

} // namespace sg::cpu
