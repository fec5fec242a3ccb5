# Block library. An OBJECT library: its blocks register themselves by static objects,
# which a static archive would drop (YosysHQ/yosys#3241).
file(GLOB_RECURSE MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mvl_models OBJECT ${MODELS_SOURCES})
# Eigen: companion-matrix roots and matrix exponentials of models/control/.
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(mvl_models PUBLIC mvl_engine Eigen3::Eigen)
