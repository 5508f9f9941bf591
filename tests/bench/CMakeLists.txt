# Each *_bench.cpp is one benchmark program; they print figures and never fail on a timing.
if(EMSCRIPTEN)
  # flight_bench alone, as wasm: the same flights timed by the same code as the native build,
  # for tests/bench/wasm_vs_native.mjs (Node) and browser_drag.mjs (Chromium). It links as the
  # app's module does (bamboo_wasm_link, wasm-bindings/CMakeLists.txt); the designs are
  # embedded, as a page has no file system. Built on request only: scripts/build-wasm.sh --bench.
  add_executable(flight_bench EXCLUDE_FROM_ALL flight_bench.cpp)
  set_target_properties(flight_bench PROPERTIES SUFFIX ".mjs")
  target_link_libraries(flight_bench PRIVATE bamboo_core bamboo_wasm_link)
  target_compile_definitions(flight_bench PRIVATE BAMBOO_DATA_DIR="/data")
  target_link_options(flight_bench PRIVATE
    -sEXPORT_NAME=createFlightBench -sENVIRONMENT=web,node -sEXIT_RUNTIME=1
    "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/data/designs@/data/designs")
  return()
endif()

find_package(benchmark QUIET)
file(GLOB BAMBOO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BAMBOO_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bamboo_core)
  if(benchmark_FOUND)
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
  endif()
  target_compile_definitions(${name} PRIVATE BAMBOO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
