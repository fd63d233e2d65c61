#include "vlm/release_texts.h"

#include "util/error.h"
#include "vlm/python_source.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace sg {

namespace {

// An f-string's fields replaced: module constants by their values, the script's variables by our
// placeholders. Anything else is an expression we do not evaluate.
std::string template_text(const PyString& literal, const PythonSource& source,
                          const std::map<std::string, std::string>& variables, const std::string& where) {
    std::string out;
    for (const auto& piece : split_fstring(literal.value, source.origin())) {
        if (!piece.field) {
            out += piece.text;
            continue;
        }
        if (!piece.spec.empty())
            throw Error(source.origin(), where + ": the field {" + piece.text + ":" + piece.spec +
                                             "} has a format spec this reader does not apply");
        if (auto v = variables.find(piece.text); v != variables.end()) {
            out += "{" + v->second + "}";
        } else if (std::regex_match(piece.text, std::regex("[A-Z][A-Z0-9_]*"))) {
            out += source.constant(piece.text);
        } else {
            throw Error(source.origin(), where + ": unexpected field {" + piece.text + "}");
        }
    }
    return out;
}

// generate_objects_info's line: bbox['bbox_id'], bbox['target'] and bbox['bbox_3d'][k]:.Nf fields.
TableFormat table_format(const PythonSource& utils) {
    const std::string fn = "generate_objects_info";
    TableFormat t;
    t.origin = utils.origin() + " (" + fn + ")";
    const std::regex field(R"((\w+)\[['"](\w+)['"]\](?:\[(\d)\])?)");
    const std::regex decimals(R"(\.(\d)f)");
    for (const auto& piece : split_fstring(utils.fstring_after(fn, "join(").value, utils.origin())) {
        TableField f;
        std::smatch m;
        if (!piece.field) {
            f.text = piece.text;
        } else if (!std::regex_match(piece.text, m, field)) {
            throw Error(t.origin, "unexpected field {" + piece.text + "} in the object line");
        } else if (m[2] == "bbox_id" && !m[3].matched && piece.spec.empty()) {
            f.kind = TableField::Kind::Id;
        } else if (m[2] == "target" && !m[3].matched && piece.spec.empty()) {
            f.kind = TableField::Kind::Label;
        } else if (m[2] == "bbox_3d" && m[3].matched && std::regex_match(piece.spec, m, decimals)) {
            f.kind = TableField::Kind::Number;
            f.decimals = std::stoi(m[1]);
            std::smatch index;
            std::regex_match(piece.text, index, field);
            f.box_index = std::stoi(index[3]);
            if (f.box_index > 5) throw Error(t.origin, "bbox_3d index " + index[3].str() + " out of 0-5");
        } else {
            throw Error(t.origin, "unexpected field {" + piece.text +
                                      (piece.spec.empty() ? "" : ":" + piece.spec) + "} in the object line");
        }
        t.line.push_back(f);
    }
    t.skipped_labels = utils.string_list_after(fn, "not in");
    return t;
}

} // namespace

ReleaseTexts load_release_texts(const std::filesystem::path& dir, const std::string& dataset_name) {
    const std::string dataset = dataset_name.empty() ? "nr3d" : dataset_name;
    if (dataset != "nr3d" && dataset != "scanrefer")
        throw Error("release texts",
                    "dataset '" + dataset + "': the release has scripts for nr3d and scanrefer");
    if (!std::filesystem::is_directory(dir))
        throw Error(dir.string(), "--release-dir is not a folder (expected a clone of SeeGround's release)");
    ReleaseTexts r;
    r.dir = dir;
    r.dataset = dataset;

    const auto prompt_file = dir / "prompts" / "parsing_query.txt";
    const PythonSource parse_script =
        PythonSource::load(dir / "parse_query" / ("generate_query_data_" + dataset + ".py"));
    const std::string parse_user =
        template_text(parse_script.fstring_after("process_reference_item", "input_prompt"), parse_script,
                      {{"caption", "query"}}, "input_prompt");
    r.parse =
        PromptTemplate::from_sections({{"system", read_release_file(prompt_file)}, {"user", parse_user}},
                                      prompt_file.string() + " + " + parse_script.origin(), {"query"});

    const PythonSource inference = PythonSource::load(dir / "inference" / ("inference_" + dataset + ".py"));
    // The release always sends the image (use_image defaults to True): the text of that branch.
    const std::string choose_user =
        template_text(inference.fstring_after("create_openai_messages", "if use_image"), inference,
                      {{"objects_info", "spatial_text"}, {"query", "query"}}, "create_openai_messages");
    r.choose =
        PromptTemplate::from_sections({{"system", inference.constant("SYSTEM_INFO")}, {"user", choose_user}},
                                      inference.origin(), {"query", "spatial_text"});
    r.table = table_format(PythonSource::load(dir / "inference" / "utils.py"));
    return r;
}

std::optional<std::filesystem::path> release_dir_from(const std::optional<std::string>& option) {
    if (option && !option->empty()) return std::filesystem::path(*option);
    if (const char* env = std::getenv("SEEGROUND_RELEASE_DIR"); env && *env)
        return std::filesystem::path(env);
    return std::nullopt;
}

} // namespace sg
