#pragma once
// The texts SeeGround's public release sends, read from the user's own clone of it (--release-dir or
// SEEGROUND_RELEASE_DIR): the project ships none of them. From the clone:
//   prompts/parsing_query.txt                          the parse turn's system prompt, as it is
//   parse_query/generate_query_data_<dataset>.py       the parse turn's user text (process_reference_item)
//   inference/inference_<dataset>.py                   SYSTEM_INFO and the image turn's text of
//                                                      create_openai_messages, with its constants
//   inference/utils.py                                 the object table's line (generate_objects_info)
// Every missing file or constant is an sg::Error naming the file and what is missing.
#include "prompt/table_format.h"
#include "vlm/prompt_template.h"

#include <filesystem>
#include <optional>
#include <string>

namespace sg {

struct ReleaseTexts {
    std::filesystem::path dir;
    std::string dataset;                  // nr3d or scanrefer: whose scripts were read
    std::optional<PromptTemplate> parse;  // [system], [user] with {query}
    std::optional<PromptTemplate> choose; // [system], [user] with {spatial_text} and {query}
    TableFormat table;                    // the object lines and the labels left out
};

// dataset: "nr3d" (default when empty) or "scanrefer"; the two scripts send the same texts today.
ReleaseTexts load_release_texts(const std::filesystem::path& dir, const std::string& dataset = "nr3d");

// The clone named by option (--release-dir), else by SEEGROUND_RELEASE_DIR; nullopt when neither is set.
std::optional<std::filesystem::path> release_dir_from(const std::optional<std::string>& option);

} // namespace sg
