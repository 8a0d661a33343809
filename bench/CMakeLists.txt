# The benchmark: one source, built against ilumina and against Mesa.
add_executable(bench_ilumina bench.c)
target_link_libraries(bench_ilumina PRIVATE ilumina m)
if(ILUMINA_MESA_OSMESA AND ILUMINA_SYSTEM_OSMESA_INCLUDE)
  add_executable(bench_mesa bench.c)
  target_include_directories(bench_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(bench_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
endif()
