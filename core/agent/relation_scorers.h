#pragma once
// How the offline agent judges each relation kind, one row per kind (relation_scorers.cpp): its default
// weight, how a candidate is measured against an anchor, and how the candidates are ranked when the
// relation names none. A kind's words are its language row (language/relation_spec.cpp); its geometry
// is here, because the language module knows no boxes. Adding a kind is one row there and one row here,
// plus a fit or a ranking when it needs new geometry (relation_geometry.h). A kind without its row here
// does not compile.
#include "agent/relation_geometry.h"

#include <span>

namespace sg::relation_detail {

// How a relation with anchors measures a candidate: by the gap between the boxes ("next to"), by the
// distance between their centres on the floor ("farthest", "across from"), by a fit of the two boxes
// ("on", "left of"), or against two anchors at once ("between"). None: the kind takes no anchor, and a
// relation of it that has one scores every candidate 0.
enum class AnchorMeasure { None, Gap, CentreDistance, Fit, Between };

struct RelationScorer {
    RelationKind kind;
    float weight; // the default weight: ScoringParams::weights, keyed by the kind's name
    AnchorMeasure with_anchor;
    PairFit fit;            // for AnchorMeasure::Fit
    Ranking without_anchor; // nullptr: the relation cannot be judged without an anchor
};

// Every kind's row, in enum order.
std::span<const RelationScorer> relation_scorers();
const RelationScorer& relation_scorer(RelationKind kind);

} // namespace sg::relation_detail
