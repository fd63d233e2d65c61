# Agents that parse a query and choose an object: offline and VLM.
sg_module(agent
  SOURCES
    attributes.cpp
    binary_scores.cpp
    candidate_ranking.cpp
    detection_confidence.cpp
    duplicate_detections.cpp
    evidence.cpp
    fragment_prior.cpp
    object_lookup.cpp
    offline_agent.cpp
    relation_scorers.cpp
    relation_scores.cpp
    replay_agent.cpp
    scoring_params.cpp
    unary_scores.cpp
    viewer.cpp
    vlm_agent.cpp
    vlm_settings.cpp
  PUBLIC image language scene view vlm
  PRIVATE util
)
