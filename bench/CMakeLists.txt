# The benchmark: one source, built against ilumina and against Mesa.
add_executable(bench_ilumina bench.c)
target_link_libraries(bench_ilumina PRIVATE ilumina m)
if(ILUMINA_MESA_OSMESA AND ILUMINA_SYSTEM_OSMESA_INCLUDE)
  add_executable(bench_mesa bench.c)
  target_include_directories(bench_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(bench_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
endif()
# The machine's limits (memory bandwidth, double-precision throughput), for
# reading the benchmark against; x86-64 only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_package(Threads REQUIRED)
  add_executable(bench_limits limits.c)
  target_link_libraries(bench_limits PRIVATE Threads::Threads)
endif()
