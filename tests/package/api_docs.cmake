# Builds the API reference (the vde_docs target, cmake/ApiDocs.cmake) and checks that it is one:
# Doxygen ran without warnings, the main page is docs/embedding.md, and the headers' plain //
# comments reached the pages through cmake/doxygen-comments.sed, both the kind above a
# declaration and the kind after a member. Run by ctest as `cmake -P api_docs.cmake` with
# BUILD_DIR, VDE's build folder.
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED BUILD_DIR)
  message(FATAL_ERROR "api_docs.cmake: -DBUILD_DIR=... is required")
endif()
set(html ${BUILD_DIR}/docs/api/html)
file(REMOVE_RECURSE ${html}) # a page left from an earlier build proves nothing
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target vde_docs
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building vde_docs failed (${rc}):\n${out}\n${err}")
endif()
# QUIET doxygen prints nothing but its warnings.
string(FIND "${out}${err}" "warning:" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "doxygen warned:\n${out}\n${err}")
endif()

# page: a file under html/; text: what it must say (the pages' HTML keeps plain words intact).
function(expect page text)
  if(NOT EXISTS ${html}/${page})
    message(FATAL_ERROR "the API reference has no ${page} (in ${html})")
  endif()
  file(READ ${html}/${page} body)
  string(FIND "${body}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${html}/${page} does not say \"${text}\"")
  endif()
endfunction()

expect(index.html "Embedding VDE")
# A comment above a declaration (// read as ///) ...
expect(terrain__mesh_8hpp.html "when a heightmap cannot be read (as load_world")
# ... and one after a member (// read as ///<).
expect(structvde_1_1TerrainMesh.html "three per triangle, wound anticlockwise seen from above")
expect(classvde_1_1Simulation.html "add_vehicle")
expect(sweep_8hpp.html "run_sweep")
message(STATUS "API reference: ${html}/index.html")
