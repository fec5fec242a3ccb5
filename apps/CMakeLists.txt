file(GLOB APPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mvlsim ${APPS_SOURCES})
target_link_libraries(mvlsim PRIVATE mvl_models mvl_netlists mvl_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(mvlsim PRIVATE MVLSIM_VERSION="${PROJECT_VERSION}")
# The REPL's line editor (apps/repl_line_editor.cpp): libedit, Debian libedit-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
target_link_libraries(mvlsim PRIVATE PkgConfig::LIBEDIT)
