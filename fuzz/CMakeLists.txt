# libFuzzer targets, one per parser of untrusted input (SG_FUZZ=ON, clang only; `make fuzz` drives them).
# They link a copy of just the parser sources built with coverage and sanitizers, so this tree never
# touches the Release build and compiles in seconds.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SG_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang (bash scripts/install-deps.sh --fuzz installs it)")
endif()

# -fno-sanitize-recover: a UBSan report must stop the run and leave a crash file, like an ASan one.
set(SG_FUZZ_SANITIZERS address,undefined)
set(SG_FUZZ_COMMON -g -O1 -fno-omit-frame-pointer -fno-sanitize-recover=all)

add_library(seeground_parsers STATIC
  ${CMAKE_SOURCE_DIR}/core/scene/ply_header.cpp
  ${CMAKE_SOURCE_DIR}/core/scene/ply_reader.cpp
  ${CMAKE_SOURCE_DIR}/core/scene/olt.cpp
  ${CMAKE_SOURCE_DIR}/core/util/json_file.cpp
  ${CMAKE_SOURCE_DIR}/core/util/atomic_file.cpp
  ${CMAKE_SOURCE_DIR}/core/util/checked_number.cpp
  ${CMAKE_SOURCE_DIR}/core/util/input_file.cpp
  ${CMAKE_SOURCE_DIR}/core/util/terminal_text.cpp
  ${CMAKE_SOURCE_DIR}/core/util/utf8.cpp
  ${CMAKE_SOURCE_DIR}/core/scene/scene_limits.cpp
  ${CMAKE_SOURCE_DIR}/core/eval/query.cpp
  ${CMAKE_SOURCE_DIR}/core/eval/dataset_readers.cpp
  ${CMAKE_SOURCE_DIR}/core/eval/record_check.cpp
  ${CMAKE_SOURCE_DIR}/core/eval/release_import.cpp
  ${CMAKE_SOURCE_DIR}/core/eval/results_log.cpp
  ${CMAKE_SOURCE_DIR}/core/util/base64.cpp
  ${CMAKE_SOURCE_DIR}/core/vlm/answer_parse.cpp)
target_include_directories(seeground_parsers PUBLIC ${CMAKE_SOURCE_DIR}/core)
target_compile_definitions(seeground_parsers PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_options(seeground_parsers PUBLIC ${SG_FUZZ_COMMON}
                       -fsanitize=fuzzer-no-link,${SG_FUZZ_SANITIZERS})
target_link_libraries(seeground_parsers PUBLIC nlohmann_json::nlohmann_json glm::glm)

# The camera options: the command line's parsing (app/args, app/view_args) and the view strategies.
add_library(seeground_view_options STATIC
  ${CMAKE_SOURCE_DIR}/app/args.cpp
  ${CMAKE_SOURCE_DIR}/app/view_args.cpp
  ${CMAKE_SOURCE_DIR}/core/pipeline/option_limits.cpp
  ${CMAKE_SOURCE_DIR}/core/pipeline/grounding_settings.cpp
  ${CMAKE_SOURCE_DIR}/core/render/render_options.cpp
  ${CMAKE_SOURCE_DIR}/core/view/strategy.cpp
  ${CMAKE_SOURCE_DIR}/core/view/camera.cpp
  ${CMAKE_SOURCE_DIR}/core/scene/scene.cpp)
target_include_directories(seeground_view_options PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(seeground_view_options PUBLIC seeground_parsers)

set(SG_FUZZ_TARGETS fuzz_ply fuzz_olt fuzz_queries fuzz_scanrefer fuzz_nr3d fuzz_answer_parse
                    fuzz_lenient_json fuzz_view_options fuzz_json_entry fuzz_release_room_log
                    fuzz_release_pred fuzz_results_resume fuzz_settings_table)
foreach(t ${SG_FUZZ_TARGETS})
  add_executable(${t} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
  target_link_libraries(${t} PRIVATE seeground_parsers seeground_view_options)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,${SG_FUZZ_SANITIZERS})
endforeach()
add_custom_target(fuzz_all DEPENDS ${SG_FUZZ_TARGETS})
