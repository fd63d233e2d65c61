#pragma once
// The measurements the relation scorers are made of (binary_scores.cpp, unary_scores.cpp), named so the
// table of scorers (relation_scorers.cpp) can point at them.
#include "agent/relation_scores.h"

#include <vector>

namespace sg::relation_detail {

// How well `subject` relates to `ref`, in [0, 1].
using PairFit = float (*)(const Box& subject, const Box& ref, const ViewerFrame& viewer,
                          const ScoringParams& p);
// Each candidate's score for a relation without an anchor, in [0, 1], 1 for the best.
using Ranking = std::vector<float> (*)(const Relation& r, const RelationInput& in);

// Fits to one anchor. The view words want the subject near the anchor as well as on its side.
float left_of_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float right_of_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float in_front_of_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float behind_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float on_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float above_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float under_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float inside_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);
float along_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p);

// Rankings among the candidates, in the viewer's frame or by size; an ordinal ("the second from the
// left") picks that rank instead of preferring the extreme.
std::vector<float> leftmost(const Relation& r, const RelationInput& in);
std::vector<float> rightmost(const Relation& r, const RelationInput& in);
std::vector<float> frontmost(const Relation& r, const RelationInput& in);
std::vector<float> backmost(const Relation& r, const RelationInput& in);
std::vector<float> largest(const Relation& r, const RelationInput& in);
std::vector<float> smallest(const Relation& r, const RelationInput& in);
std::vector<float> tallest(const Relation& r, const RelationInput& in);
std::vector<float> shortest(const Relation& r, const RelationInput& in);
std::vector<float> longest(const Relation& r, const RelationInput& in);
std::vector<float> highest(const Relation& r, const RelationInput& in);
std::vector<float> lowest(const Relation& r, const RelationInput& in);
// Places: in the room, or among the candidates.
std::vector<float> in_corner(const Relation& r, const RelationInput& in);
std::vector<float> against_wall(const Relation& r, const RelationInput& in);
std::vector<float> in_room_centre(const Relation& r, const RelationInput& in);
std::vector<float> in_middle(const Relation& r, const RelationInput& in);

} // namespace sg::relation_detail
