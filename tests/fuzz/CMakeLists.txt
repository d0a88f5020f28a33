# Regenerates the seed corpus from the protocol test samples; not a test.
add_executable(decoder_corpus_gen make_corpus.cpp)
target_link_libraries(decoder_corpus_gen PRIVATE aquapool_protocol_samples aquapool_warnings)

# The journal fuzzer's seed corpus; not a test.
add_executable(journal_corpus_gen make_journal_corpus.cpp)
target_link_libraries(journal_corpus_gen PRIVATE aquapool_pools aquapool_warnings)

# libFuzzer exists only in clang. The codec's sources are compiled into the fuzzer
# itself, not linked from aquapool_protocol, so that they carry the coverage
# instrumentation the fuzzer steers by.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_executable(decoder_fuzz decoder_fuzz.cpp
    ${AQUAPOOL_SOURCE_ROOT}/protocol/codec.cpp
    ${AQUAPOOL_SOURCE_ROOT}/protocol/error.cpp
  )
  target_include_directories(decoder_fuzz PRIVATE ${AQUAPOOL_SOURCE_ROOT})
  target_compile_options(decoder_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(decoder_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(decoder_fuzz PRIVATE aquapool_warnings)

  # Replays the seed corpus only (-runs=0): cheap enough for every CI run.
  add_test(NAME decoder_fuzz_corpus COMMAND decoder_fuzz -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/decoder)
  set_tests_properties(decoder_fuzz_corpus PROPERTIES LABELS "fuzz" TIMEOUT 120)

  # The journal and snapshot reader, built the same way (tests/fuzz/run_fuzzers.sh runs both for long).
  add_executable(journal_fuzz journal_fuzz.cpp
    ${AQUAPOOL_SOURCE_ROOT}/pools/journal_format.cpp
    ${AQUAPOOL_SOURCE_ROOT}/pools/crc32c.cpp
  )
  target_include_directories(journal_fuzz PRIVATE ${AQUAPOOL_SOURCE_ROOT})
  target_compile_options(journal_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(journal_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(journal_fuzz PRIVATE aquapool_warnings)
  add_test(NAME journal_fuzz_corpus COMMAND journal_fuzz -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/journal)
  set_tests_properties(journal_fuzz_corpus PROPERTIES LABELS "fuzz" TIMEOUT 120)
endif()
