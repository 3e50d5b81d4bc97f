# fuzz_config: the libFuzzer target of the YAML + units front end (fuzz_config.cpp). Built only
# with DEMCAL_BUILD_FUZZ=ON and clang (preset `fuzz`); the whole build is then instrumented
# (fuzzer-no-link, ASan, UBSan) so coverage guides the search through our parsers.
add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE demcal_experiments demcal_warnings)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_config PRIVATE
                           DEMCAL_FUZZ_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")
