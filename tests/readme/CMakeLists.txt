# SPDX-License-Identifier: MIT
# Every example in README.md runs against the default store (label `readme`).
# readme_examples.py reads the examples out of README.md itself (each fenced
# block carries a <!-- readme-test: KIND --> marker); the C and C++ blocks are
# written out at configure time and built here against fpo::runtime, so an
# edit of the README reconfigures, rebuilds and reruns them.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "README examples: no python3, tests/readme left out")
  return()
endif()

set(readme ${PROJECT_SOURCE_DIR}/README.md)
set(harness ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py)
set(store_dir ${CMAKE_CURRENT_BINARY_DIR}/default-store)
set(store ${store_dir}/fpo-tiles.sqlite)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(snippets ${CMAKE_CURRENT_BINARY_DIR}/snippets)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${readme} ${harness})

# Every fenced block has a valid marker (a new example is tested or says why not).
add_test(NAME readme.markers COMMAND ${Python3_EXECUTABLE} ${harness} check ${readme})

# The default store, as scripts/quickstart makes it, once for all examples.
add_test(NAME readme.default_store
  COMMAND ${Python3_EXECUTABLE} ${harness} build-store ${readme} --fpo $<TARGET_FILE:fpo>
          --store ${store} --make-script ${PROJECT_SOURCE_DIR}/scripts/make-default-store --jobs 2)
set_tests_properties(readme.default_store PROPERTIES FIXTURES_SETUP readme_store TIMEOUT 900)

add_test(NAME readme.inline_sqlite
  COMMAND ${Python3_EXECUTABLE} ${harness} inline-sqlite ${readme} --fpo $<TARGET_FILE:fpo>
          --store ${store} --work ${work} --source ${PROJECT_SOURCE_DIR})
set_tests_properties(readme.inline_sqlite PROPERTIES FIXTURES_REQUIRED readme_store)

execute_process(COMMAND ${Python3_EXECUTABLE} ${harness} list ${readme}
                OUTPUT_VARIABLE blocks OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${Python3_EXECUTABLE} ${harness} write-snippets ${readme} --out-dir ${snippets})
string(REPLACE "\n" ";" blocks "${blocks}")
foreach(entry IN LISTS blocks)  # name:kind
  string(REPLACE ":" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 kind)
  if(kind STREQUAL "sh")
    add_test(NAME readme.${name}
      COMMAND ${Python3_EXECUTABLE} ${harness} run-sh ${readme} --block ${name} --fpo $<TARGET_FILE:fpo>
              --store ${store} --work ${work} --source ${PROJECT_SOURCE_DIR})
  elseif(kind STREQUAL "jobs-file")
    add_test(NAME readme.${name}
      COMMAND ${Python3_EXECUTABLE} ${harness} run-jobs-file ${readme} --block ${name}
              --fpo $<TARGET_FILE:fpo> --work ${work})
  else()
    if(kind STREQUAL "c")
      set(source ${snippets}/${name}.c)
    else()
      set(source ${snippets}/${name}.cpp)
    endif()
    add_executable(fpo_readme_${name} ${source})
    target_link_libraries(fpo_readme_${name} PRIVATE fpo::runtime fpo::warnings)
    # A README example may name a value only to show it (`auto film = ...`).
    target_compile_options(fpo_readme_${name} PRIVATE -Wno-unused-variable -Wno-unused-but-set-variable)
    set_target_properties(fpo_readme_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                          C_EXTENSIONS OFF CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    add_test(NAME readme.${name}
      COMMAND ${Python3_EXECUTABLE} ${harness} run-program ${readme} --name ${name}
              --program $<TARGET_FILE:fpo_readme_${name}> --store ${store} --work ${work})
  endif()
  set_tests_properties(readme.${name} PROPERTIES FIXTURES_REQUIRED readme_store LABELS readme)
endforeach()

set_tests_properties(readme.markers readme.default_store readme.inline_sqlite PROPERTIES LABELS readme)
