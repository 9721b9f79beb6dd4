# Writes a C++ source holding each shader file as a raw string literal (run by shaders/CMakeLists.txt).
# Inputs: OUTPUT (the .cpp to write), SHADERS ("name=path|name=path|...").
string(REPLACE "|" ";" SHADERS "${SHADERS}")
set(body "// Generated from shaders/ by embed_shaders.cmake; do not edit.\n#include \"gpu/embedded_shaders.h\"\nnamespace pv::shaders {\n")
foreach(entry IN LISTS SHADERS)
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 path)
  file(READ "${path}" text)
  string(APPEND body "const char* const ${name} = R\"pvglsl(${text})pvglsl\";\n")
endforeach()
string(APPEND body "}  // namespace pv::shaders\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
