#pragma once
// At most one frame's CPU work (render, visibility, markers, image encode) per core at a time, across
// the whole process. An evaluation runs more queries than cores so that requests to a VLM stay in
// flight while others render; without the gate every worker renders at once, each renders at a
// fraction of a core, and all their requests leave late together (measured at the start of a 16-in-
// flight run: no request in flight for half a second while 18 first renders shared two cores).
#include <semaphore>

namespace sg {

class CpuSlot {
  public:
    CpuSlot();  // waits for a free slot
    ~CpuSlot(); // frees it
    CpuSlot(const CpuSlot&) = delete;
    CpuSlot& operator=(const CpuSlot&) = delete;
};

} // namespace sg
