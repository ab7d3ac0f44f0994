# arcbench::gpu: the Vulkan compute backend.  Shaders are compiled by glslangValidator into the
# build folder, validated by spirv-val, and embedded (STYLE.md, principle 10).
find_package(Vulkan REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

set(shader_dir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(names)
set(files)
# arcbench_shader(NAME SOURCE DEFINES...): one variant of a shader.
function(arcbench_shader name source)
  set(spv ${shader_dir}/${name}.spv)
  add_custom_command(OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${shader_dir}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/cpu/include/arcbench ${ARGN} -o ${spv} ${PROJECT_SOURCE_DIR}/shaders/${source}
    COMMAND ${SPIRV_VAL} --target-env vulkan1.1 ${spv}
    DEPENDS ${PROJECT_SOURCE_DIR}/shaders/${source} ${PROJECT_SOURCE_DIR}/shaders/cubic.glsl ${PROJECT_SOURCE_DIR}/shaders/quadrature.glsl
            ${PROJECT_SOURCE_DIR}/cpu/include/arcbench/batch_contract.h
    COMMENT "Compiling and validating shader ${name}")
  set(names ${names} ${name} PARENT_SCOPE)
  set(files ${files} ${spv} PARENT_SCOPE)
endfunction()

arcbench_shader(evaluate_f32 evaluate.comp)
arcbench_shader(evaluate_f64 evaluate.comp -DARCBENCH_DOUBLE)
arcbench_shader(arclength_f32 arclength.comp)
arcbench_shader(arclength_f64 arclength.comp -DARCBENCH_DOUBLE)
arcbench_shader(inverse_f32 inverse.comp)
arcbench_shader(inverse_f64 inverse.comp -DARCBENCH_DOUBLE)
arcbench_shader(gauss_legendre_f32 gauss_legendre.comp)
arcbench_shader(gauss_legendre_f64 gauss_legendre.comp -DARCBENCH_DOUBLE)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
string(REPLACE ";" "," name_list "${names}")
string(REPLACE ";" "," file_list "${files}")
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DNAMES=${name_list} -DFILES=${file_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
  DEPENDS ${files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
  COMMENT "Embedding SPIR-V")

add_library(arcbench_gpu STATIC src/vulkan_context.cpp src/gpu_batch.cpp src/vulkan_engine.cpp ${embedded})
add_library(arcbench::gpu ALIAS arcbench_gpu)
target_include_directories(arcbench_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arcbench_gpu PUBLIC arcbench::cpu Vulkan::Vulkan PRIVATE arcbench_warnings)
# The C API idiom `VkXxx info{VK_STRUCTURE_TYPE_...}` zero-fills the rest on purpose.
target_compile_options(arcbench_gpu PRIVATE -Wno-missing-field-initializers)
