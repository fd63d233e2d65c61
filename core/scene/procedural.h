#pragma once
// Small scenes built from code, for tests and for a first look without any data: a walled room with
// a ceiling, furniture made of boxes, sampled as coloured points and as a mesh.
#include "scene/scene.h"

namespace sg {

struct ProceduralRoomOptions {
    float points_per_m2 = 1500.0f; // surface sampling density
    bool with_mesh = true;
    bool with_ceiling = true;
    unsigned seed = 7;
};

Scene make_procedural_room(const ProceduralRoomOptions& options = {});

// Builder used by make_procedural_room and by tests that need a specific layout.
class SceneBuilder {
  public:
    explicit SceneBuilder(float points_per_m2, unsigned seed = 7);
    // A solid box part of an object (id >= 0) or of the room (id < 0: walls, floor, ceiling).
    void add_box(int object_id, const Box& box, Rgb8 color);
    // Registers the object; its box is the union of its parts.
    void add_object(int id, const std::string& label);
    Scene build(const std::string& name, bool with_mesh);

  private:
    float density_;
    uint64_t rng_;
    Scene scene_;
    Mesh mesh_;
    std::vector<std::pair<int, Box>> parts_;
    float uniform();
};

} // namespace sg
