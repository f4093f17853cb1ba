# A port team's test harness in miniature: a project of its own that finds an installed glint
# with find_package and links the three targets a harness needs (tests/install/consumer.sh).
cmake_minimum_required(VERSION 3.25)
project(glint_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(GLINT_REQUIRED_VERSION 0.1 CACHE STRING "the glint version asked for")
find_package(glint ${GLINT_REQUIRED_VERSION} CONFIG REQUIRED)
message(STATUS "glint ${glint_VERSION} from ${glint_DIR}; glint executable ${GLINT_EXECUTABLE}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE glint::render glint::diff glint::golden)
