# Talking to an OpenAI-compatible server: messages, retries, caching, transcripts, and the
# release's texts read from a clone of it.
sg_module(vlm
  SOURCES
    answer_parse.cpp
    chat_client.cpp
    chat_message.cpp
    credentials.cpp
    endpoint_set.cpp
    prompt_template.cpp
    python_source.cpp
    release_answer.cpp
    release_texts.cpp
    request_pool.cpp
    response_cache.cpp
    retry.cpp
    transcript.cpp
  PUBLIC image prompt util
  EXTERNAL_PRIVATE CURL::libcurl
)
