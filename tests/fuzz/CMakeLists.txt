# libFuzzer harnesses, one per reader (docs/FUZZING.md); only with -DPOLYVIEW_FUZZ=ON and clang.
# The libraries are already instrumented (the top-level CMakeLists.txt); these link libFuzzer's main.
function(pv_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp fuzz_input_file.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(${name} PRIVATE ${F_LIBS} polyview_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pv_fuzz_target(fuzz_scene LIBS pv_scene)
pv_fuzz_target(fuzz_scene_source LIBS pv_scene)
pv_fuzz_target(fuzz_override LIBS pv_scene)
pv_fuzz_target(fuzz_mesh LIBS pv_mesh)
pv_fuzz_target(fuzz_object_movie LIBS pv_ibr pv_scene)
pv_fuzz_target(fuzz_image LIBS pv_image)
# The frame-list parser alone: it needs only pv_core, while pv_batch would bring the renderer.
pv_fuzz_target(fuzz_frame_list SOURCES ${PROJECT_SOURCE_DIR}/lib/batch/frame_list.cpp LIBS pv_core)
