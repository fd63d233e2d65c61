#pragma once
// floor/ceil without a libm call (baseline x86-64 has no SSE4.1 round); exact for |v| < 2^31. Shared by
// the point and line rasterisers, whose pixel coverage must agree.

namespace sg::cpu {

inline int floor_i(float v) {
    const int i = int(v);
    return i - (v < float(i));
}
inline int ceil_i(float v) {
    const int i = int(v);
    return i + (v > float(i));
}

} // namespace sg::cpu
