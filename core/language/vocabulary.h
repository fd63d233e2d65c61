#pragma once
// The object vocabulary: concepts named after ScanNet / ScanNet200 / raw ScanNet categories, each with
// the surface forms people use for it ("couch", "sofa", "loveseat"), a parent concept for the
// "office chair is a chair" hierarchy, and related concepts that are easily confused ("desk" ~ "table").
// Structural words ("wall", "corner", "room") are concepts too, flagged, so the parser can tell that
// "the picture on the wall" is about a picture.
#include <map>
#include <string>
#include <vector>

namespace sg {

struct Concept {
    std::string name;               // canonical, e.g. "trash can"
    std::vector<std::string> forms; // surface forms, name included
    std::string parent;             // more general concept ("" at the top)
    std::vector<std::string> related;
    bool structural = false; // part of the room, never an object of the table
};

class Vocabulary {
  public:
    static const Vocabulary& builtin();

    explicit Vocabulary(std::vector<Concept> concepts);

    // Concepts whose forms stem to `stemmed_key` (spaces or none: "night stand" == "nightstand").
    [[nodiscard]] std::vector<int> find(const std::string& stemmed_phrase) const;
    // Only forms spelled with exactly these words and spaces ("stack of chair").
    [[nodiscard]] std::vector<int> find_spaced(const std::string& stemmed_phrase) const;
    [[nodiscard]] const Concept& concept_at(int index) const { return concepts_[size_t(index)]; }
    [[nodiscard]] int index_of(const std::string& name) const; // -1 when unknown
    [[nodiscard]] size_t size() const { return concepts_.size(); }
    // Steps from `descendant` up to `ancestor` (0 = same, -1 = not an ancestor).
    [[nodiscard]] int ancestor_distance(int ancestor, int descendant) const;
    [[nodiscard]] bool related(int a, int b) const;
    // Concepts of a stemmed phrase, falling back to its longest known suffix ("open kitchen cabinet"
    // -> "kitchen cabinet"), so unseen scene labels still sit in the hierarchy.
    [[nodiscard]] std::vector<int> find_with_suffix(const std::string& stemmed_phrase, bool* exact) const;
    // Longest span length (in words) of any form, for the mention scanner.
    [[nodiscard]] size_t longest_form_words() const { return longest_; }

  private:
    std::vector<Concept> concepts_;
    std::map<std::string, std::vector<int>> by_key_;    // stemmed form without spaces
    std::map<std::string, std::vector<int>> by_spaced_; // stemmed form as written
    std::map<std::string, int> by_name_;
    size_t longest_ = 1;
};

// Key used for every phrase comparison: stem_phrase() with spaces removed ("Night Stands" -> "nightstand").
std::string compact_key(const std::string& stemmed_phrase);

// The concept table itself (vocabulary_data.cpp).
std::vector<Concept> builtin_concepts();

} // namespace sg
