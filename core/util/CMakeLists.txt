# Errors, checked numbers, files, text and the thread pool: depends on nothing of ours.
sg_module(util
  SOURCES
    allocator.cpp
    atomic_file.cpp
    base64.cpp
    checked_number.cpp
    cpu_gate.cpp
    folder_lock.cpp
    input_file.cpp
    json_file.cpp
    sha256.cpp
    terminal_text.cpp
    thread_pool.cpp
    utf8.cpp
  EXTERNAL_PUBLIC nlohmann_json::nlohmann_json Threads::Threads
)
