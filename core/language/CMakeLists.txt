# The query's words: tokens, labels, relations and the offline parse.
sg_module(language
  SOURCES
    label_match.cpp
    lexicon.cpp
    mentions.cpp
    query_parser.cpp
    query_structure.cpp
    relation_binder.cpp
    relation_binder_places.cpp
    relation_spec.cpp
    relation_words.cpp
    stand_ins.cpp
    stemmer.cpp
    target_attributes.cpp
    target_finder.cpp
    tokenizer.cpp
    viewpoint_parser.cpp
    vocabulary.cpp
    vocabulary_data.cpp
  PRIVATE util
  EXTERNAL_PUBLIC nlohmann_json::nlohmann_json
)
