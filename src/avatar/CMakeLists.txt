# The avatar (a mesh skinned to the skeleton, from data/avatar/), its GLB writer (tinygltf) and the browser
# viewer's files (built from web/ by esbuild, compiled in by viewer_assets.cmake).
find_package(TinyGLTF REQUIRED)
coverbal_module(avatar SOURCES avatar.cpp face.cpp glb.cpp head.cpp mesh_builder.cpp
  DEPS body LIBS TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
