#include "util/cpu_gate.h"

#include <algorithm>
#include <thread>

namespace sg {

namespace {
std::counting_semaphore<>& gate() {
    static std::counting_semaphore<> slots(std::max<std::ptrdiff_t>(1, std::thread::hardware_concurrency()));
    return slots;
}
} // namespace

CpuSlot::CpuSlot() {
    gate().acquire();
}
CpuSlot::~CpuSlot() {
    gate().release();
}

} // namespace sg
