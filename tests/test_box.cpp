#include "scene/box.h"

#include <catch2/catch.hpp>

using namespace sg;

TEST_CASE("iou of identical, disjoint and half-overlapping boxes", "[box]") {
    const Box a{{0, 0, 0}, {2, 2, 2}};
    CHECK(iou(a, a) == Approx(1.0));
    CHECK(iou(a, Box{{5, 0, 0}, {2, 2, 2}}) == 0.0f);
    // Shifted by half its width: intersection 4, union 12.
    CHECK(iou(a, Box{{1, 0, 0}, {2, 2, 2}}) == Approx(4.0 / 12.0));
}

TEST_CASE("gap between boxes is zero when touching", "[box]") {
    const Box a{{0, 0, 0}, {2, 2, 2}};
    CHECK(gap(a, Box{{2, 0, 0}, {2, 2, 2}}) == Approx(0.0));
    CHECK(gap(a, Box{{4, 0, 0}, {2, 2, 2}}) == Approx(2.0));
}
