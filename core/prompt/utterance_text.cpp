#include "prompt/utterance_text.h"

#include "util/terminal_text.h"

namespace sg {

std::string prompt_utterance(std::string_view utterance) {
    std::string out = printable(utterance); // \n, \r, ESC, C1 controls, invalid bytes: escaped
    // U+2028 LINE SEPARATOR and U+2029 PARAGRAPH SEPARATOR: printable UTF-8, but line breaks to a model.
    for (const auto& [seq, escaped] :
         {std::pair<std::string_view, std::string_view>{"\xe2\x80\xa8", "\\u2028"},
          {"\xe2\x80\xa9", "\\u2029"}})
        for (size_t at = out.find(seq); at != std::string::npos; at = out.find(seq, at + escaped.size()))
            out.replace(at, seq.size(), escaped);
    return out;
}

} // namespace sg
