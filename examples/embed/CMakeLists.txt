# A program outside coverbal's tree that uses the installed library:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
#   ./build-embed/embed
cmake_minimum_required(VERSION 3.25)
project(coverbal_embed LANGUAGES CXX)

find_package(coverbal CONFIG REQUIRED)

add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE coverbal::coverbal)
