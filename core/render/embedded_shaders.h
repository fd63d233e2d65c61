#pragma once
namespace sg {
// Text of shaders/<name>, embedded at build time; throws when there is no such shader.
const char* embedded_shader(const char* name);
} // namespace sg
