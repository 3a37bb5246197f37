# coverbal serve and coverbal view (server.h): HTTP and WebSocket on Boost.Beast, a client of the engine's
# public API (and the BML feedback writer, for the warnings of its own); the viewer's files come from the avatar module.
find_package(Boost 1.74 REQUIRED)
file(GLOB serve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
coverbal_module(serve WRITERS SOURCES ${serve_sources} DEPS bml production avatar render
  LIBS Boost::headers Threads::Threads pugixml::pugixml nlohmann_json::nlohmann_json)
# Beast's string_view is std::string_view (Boost 1.74 has its own otherwise).
target_compile_definitions(coverbal_serve PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)
