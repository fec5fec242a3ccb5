include(GoogleTest)
# One gtest executable per test file (tests/<folder>/<name>_test.cpp -> test_<name>), so that the
# suites mirror the tree and a failure to build one does not hide the others.
add_library(mvl_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/support/random_network.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/support/reader_fuzz.cpp)
target_include_directories(mvl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The OBJECT libraries are linked into each test executable directly: inside a static archive
# their self-registering objects would be dropped.
target_link_libraries(mvl_test_support PUBLIC mvl_engine GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(mvl_test_support PUBLIC
  MVLSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MVLSIM_SHARED_DIR="${MVLSIM_SHARED_DIR}"
  MVLSIM_BINARY="$<TARGET_FILE:mvlsim>")

foreach(suite engine models netlists apps)
  file(GLOB_RECURSE suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*_test.cpp)
  foreach(src ${suite_sources})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${name})
    add_executable(test_${name} ${src})
    target_link_libraries(test_${name} PRIVATE mvl_models mvl_netlists mvl_test_support GTest::gtest_main)
    # run_mvlsim() (tests/support) runs the executable, from any suite.
    add_dependencies(test_${name} mvlsim)
    # A file named *_slow_test.cpp holds tests too long for `make test`: label "slow" (run by
    # `make test-slow`) instead of the folder's label.
    set(label ${suite})
    if(src MATCHES "_slow_test\\.cpp$")
      set(label slow)
    endif()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  endforeach()
endforeach()

# forkpty (tests/apps/repl_pty_test.cpp, the REPL driven through a pseudo-terminal) is in libutil.
if(TARGET test_repl_pty)
  target_link_libraries(test_repl_pty PRIVATE util)
endif()
