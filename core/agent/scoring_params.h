#pragma once
// Every number the offline agent's scoring uses, in one place: how much each relation kind counts and
// how sharply each measurement separates candidates. The defaults were tuned on the dev split (per
// relation kind, never per query); a JSON object with any subset of the fields overrides them, which
// is how `seeground eval --agent-options FILE` explores alternatives.
#include "language/relation_spec.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace sg {

// Every scalar field, once: X(name, default). A field's JSON key is its name.
// clang-format off
#define SG_SCORING_FIELDS(X)                                                                               \
    X(label_weight, 2.66f)      /* per unit of label-match score (1.0 exact ... 0.55 related) */          \
    X(default_weight, 0.7f)     /* kinds missing from `weights` */                                          \
    X(near_tau, 0.8f)           /* metres: how fast "next to" fades with the gap */                         \
    X(centre_share, 0.19f)      /* share of centre distance added to the gap for "next to" */               \
    /* "next to the door" among doors: a door smaller than its label's median among the anchors seems   */ \
    /* this many metres farther per e-fold of volume it falls short, at most small_anchor_cap_m.        */ \
    X(small_anchor_m, 0.1f)                                                                                \
    X(small_anchor_cap_m, 0.15f)                                                                           \
    X(far_tau, 1.0f)            /* metres, "farthest" */                                                    \
    X(side_tau, 0.45f)          /* metres of sideways / depth offset for "left of X", "in front of X" */    \
    X(side_near_tau, 0.45f)     /* metres: "left of X" also wants to be near X */                           \
    X(front_wall_m, 1.0f)       /* metres: "in front of X" for X this close to a wall is X's room side */  \
    X(bearing_tau, 0.3f)        /* radians, "the one on the left" */                                        \
    X(depth_tau, 0.67f)         /* metres, "the front one" */                                               \
    X(size_tau, 0.6f)           /* log-volume, "the big one" */                                             \
    X(height_tau, 0.15f)        /* metres, "the tall one" */                                                \
    X(level_tau, 0.4f)          /* metres, "the top one" */                                                 \
    X(corner_tau, 0.3f)         /* metres, "in the corner" */                                               \
    X(wall_tau, 0.3f)           /* metres, "against the wall" */                                            \
    X(room_center_tau, 1.0f)    /* metres, "in the middle of the room" (RelationKind::RoomCenter) */       \
    X(middle_tau, 0.4f)         /* metres, "the middle one" of two, or when none is between two others */  \
    X(middle_span, 1.0f)        /* metres, "the middle one": between two others of its kind, this close */ \
    X(middle_central_share, 0.2f) /* and this share of being central among them all */                      \
    X(anchor_margin, 0.12f)     /* anchors: labels within this of the best label score count */             \
    X(log_floor, 0.05f)         /* 0: relation scores add up; in (0, 1): they add up on a log scale */      \
    X(negation_weight, 1.0f)    /* "not the one by the door" counts this much more than the relation */    \
    X(pick_pool_margin, 0.5f)   /* picks ("leftmost") are judged among candidates within this of the best */ \
    X(pool_label_share, 1.0f)   /* how much of the label score counts towards that pool */                  \
    /* "Second from the left" among at least row_pick_min candidates counts within rows: bands of depth */ \
    /* split by gaps of row_gap_m metres. 0 counts across all of them.                                  */ \
    X(row_pick_min, 4.0f)                                                                                  \
    X(row_gap_m, 0.6f)                                                                                     \
    /* "The table between the chairs" when only one box carries the best label: the detector likely     */ \
    /* named the other tables differently, so related labels (score >= the floor) keep this share of    */ \
    /* their gap to the best. 1 turns it off.                                                            */ \
    X(lone_label_gap, 0.2f)                                                                                \
    X(lone_label_floor, 0.5f)                                                                              \
    /* Detector fragments: per factor e a box is smaller than fragment_ratio x its label's median volume. */ \
    X(fragment_weight, 0.3f)                                                                               \
    X(fragment_ratio, 0.2f)                                                                                \
    /* Duplicate detections: of two same-label boxes overlapping this much (IoU, or the share of the    */ \
    /* smaller inside the larger), the one with the lower score, or else the smaller, is left out.      */ \
    /* 0 keeps both.                                                                                     */ \
    X(duplicate_iou, 0.4f)                                                                                 \
    X(duplicate_contained, 0.0f)                                                                           \
    /* Boxes with a detector's score (detection_confidence.h), per unit of doubt (1 - score): taken off */ \
    /* a candidate's total; metres added to the distance to an anchor ("next to the table"); share of an */ \
    /* anchor's fit lost ("on the table"). Picks ("the leftmost") are judged among the candidates that  */ \
    /* score at least pick_min_score, when any of those is in the running.                               */ \
    X(detection_weight, 0.3f)                                                                              \
    X(anchor_doubt_m, 0.4f)                                                                                \
    X(anchor_doubt_share, 0.5f)                                                                            \
    X(pick_min_score, 0.2f)
// clang-format on

struct ScoringParams {
#define SG_SCORING_FIELD(name, value) float name = value;
    SG_SCORING_FIELDS(SG_SCORING_FIELD)
#undef SG_SCORING_FIELD
    // Relation kind -> weight, from the RelationSpec rows (relation_spec.h); a missing kind uses
    // default_weight. The JSON key is the kind's name.
    std::map<RelationKind, float> weights;

    ScoringParams();
    [[nodiscard]] float weight(RelationKind kind) const;
    [[nodiscard]] nlohmann::json to_json() const;
    // Defaults, with the fields present in `overrides` replaced; unknown fields throw sg::Error.
    static ScoringParams from_json(const nlohmann::json& overrides);
};

} // namespace sg
