# Talking to an OpenAI-compatible server: messages, retries, caching, transcripts.
sg_module(vlm
  SOURCES
    answer_parse.cpp
    chat_client.cpp
    chat_message.cpp
    endpoint_set.cpp
    prompt_template.cpp
    request_pool.cpp
    response_cache.cpp
    retry.cpp
    transcript.cpp
  PUBLIC image util
  EXTERNAL_PRIVATE CURL::libcurl
)
