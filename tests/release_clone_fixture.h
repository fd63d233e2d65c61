#pragma once
// A stand-in for a user's clone of SeeGround's release, laid out like it and written in the same
// Python forms, with invented texts: the tests check that the project reads whatever the clone says
// (and names what is missing) without the project holding any of the release's own sentences.
#include "vlm_test_server.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace sgtest {

inline const char* kFakeParsePrompt = "Find target and anchors.\nAnswer as JSON.\n";
inline const char* kFakeParseScript = R"(import os

def process_reference_item(ref, program_prompt, client, args):
    caption = ref["utterance"]
    input_prompt = f"Q => {caption}"
    messages = [
        {"role": "system", "content": program_prompt},
        {"role": "user", "content": [{"type": "text", "text": input_prompt}]},
    ]
)";
inline const char* kFakeInference = R"(import torch
SYSTEM_INFO = "You pick boxes."
AXES = "Z is up, in metres."
FORMAT = 'Say \'ID: <n>\'\nthen why.'


def create_openai_messages(query, objects_info, use_image=False, image_path=None):
    messages = [{"role": "system", "content": SYSTEM_INFO},
                {"role": "user", "content": [{"type": "text", "text": f"{AXES} {objects_info} {query}"}]}]
    if use_image and image_path:
        # the picture branch
        messages[1]["content"][0] = {
            "type": "text",
            "text": f"Picture above.\n\nTable:\n{objects_info}\n\n{AXES}\n\n{FORMAT}\n\nQuery => {query}",
        }
    return messages
)";
inline const char* kFakeUtils = R"(import numpy as np

def generate_objects_info(pred_bbox_list):
    return "\n".join(
        [
            f"#{bbox['bbox_id']} {bbox['target']} size {bbox['bbox_3d'][3]:.1f} at {bbox['bbox_3d'][0]:.2f},{bbox['bbox_3d'][2]:.3f}"
            for bbox in pred_bbox_list
            if bbox["target"] not in ["wall", 'floor']
        ]
    )
)";

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// The clone's four files under dir (both datasets' scripts).
inline void write_fake_release(const std::filesystem::path& dir) {
    write_text(dir / "prompts" / "parsing_query.txt", kFakeParsePrompt);
    for (const char* ds : {"nr3d", "scanrefer"}) {
        write_text(dir / "parse_query" / (std::string("generate_query_data_") + ds + ".py"),
                   kFakeParseScript);
        write_text(dir / "inference" / (std::string("inference_") + ds + ".py"), kFakeInference);
    }
    write_text(dir / "inference" / "utils.py", kFakeUtils);
}

} // namespace sgtest
