# SPDX-License-Identifier: MIT
# Every example in README.md, and in the guides that carry readme-test markers, runs (label `readme`).
# readme_examples.py reads the examples out of the text itself (each fenced block carries a
# <!-- readme-test: KIND --> marker), so an edit of a file reconfigures, rebuilds and reruns them:
# - the README's programs are built against the installed package and run with no store path;
# - sh, jobs-file, c and c++ blocks run against the default store as the generator makes it
#   (they need `fpo`, so only with FPO_BUILD_GENERATOR);
# - python blocks run in the project's venv, skipped (exit 77) where it has no fpotiles.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "README examples: no python3, tests/readme left out")
  return()
endif()

set(harness ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py)
set(store_dir ${CMAKE_CURRENT_BINARY_DIR}/default-store)
set(store ${store_dir}/fpo-tiles.sqlite)
# The files whose examples run, and the name each one's tests carry (readme.NAME.block...).
set(example_files README.md readme docs/generator.md generator docs/partitions.md partitions
                  docs/low-level.md low_level docs/store.md store docs/sampler.md sampler)

# The README stays a guide: at most 200 lines, every fenced block marked.
add_test(NAME readme.markers
  COMMAND ${Python3_EXECUTABLE} ${harness} check ${PROJECT_SOURCE_DIR}/README.md --max-lines 200)
set_tests_properties(readme.markers PROPERTIES LABELS readme)

if(FPO_BUILD_GENERATOR)
  # The default store the README speaks of: the tracked data/default-store.fpo (that it is what
  # scripts/make-default-store makes is package.default_store_reproducible's to show).
  add_test(NAME readme.default_store
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/data/default-store.fpo ${store})
  set_tests_properties(readme.default_store PROPERTIES FIXTURES_SETUP readme_store LABELS readme)
endif()

# One file's examples: its tests are readme.PREFIX.NAME (readme.NAME for the README itself).
function(fpo_readme_examples file name)
  set(path ${PROJECT_SOURCE_DIR}/${file})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  set(snippets ${CMAKE_CURRENT_BINARY_DIR}/snippets/${name})
  if(name STREQUAL "readme")
    set(prefix readme)
  else()
    set(prefix readme.${name})
    add_test(NAME ${prefix}.markers COMMAND ${Python3_EXECUTABLE} ${harness} check ${path})
    set_tests_properties(${prefix}.markers PROPERTIES LABELS readme)
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path} ${harness})
  execute_process(COMMAND ${Python3_EXECUTABLE} ${harness} list ${path}
                  OUTPUT_VARIABLE blocks OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${harness} write-snippets ${path} --out-dir ${snippets})
  string(REPLACE "\n" ";" blocks "${blocks}")
  foreach(entry IN LISTS blocks)  # name:kind
    string(REPLACE ":" ";" pair "${entry}")
    list(GET pair 0 block)
    list(GET pair 1 kind)
    set(test ${prefix}.${block})
    if(kind STREQUAL "programs")
      # Needs the install rules only: runs in runtime-only builds too.
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} installed-programs ${path} --build-dir ${PROJECT_BINARY_DIR}
                --config $<CONFIG> --work ${work}/installed --generator ${CMAKE_GENERATOR}
                --c-compiler ${CMAKE_C_COMPILER} --cxx-compiler ${CMAKE_CXX_COMPILER}
                --datadir ${CMAKE_INSTALL_DATADIR}
                "--sanitize-flags=${FPO_SANITIZE_FLAGS}")
      set_tests_properties(${test} PROPERTIES LABELS readme TIMEOUT 300)
      if(NOT FPO_INSTALL)
        set_tests_properties(${test} PROPERTIES DISABLED ON)
      endif()
      continue()
    elseif(kind STREQUAL "python")
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} run-python ${path} --block ${block} --work ${work}
                --build-dir ${PROJECT_BINARY_DIR})
      set_tests_properties(${test} PROPERTIES LABELS readme SKIP_RETURN_CODE 77)
      continue()
    endif()
    if(NOT FPO_BUILD_GENERATOR)
      continue()
    endif()
    if(kind STREQUAL "inline")
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} inline-sqlite ${path} --fpo $<TARGET_FILE:fpo>
                --store ${store} --work ${work} --source ${PROJECT_SOURCE_DIR})
    elseif(kind STREQUAL "sh")
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} run-sh ${path} --block ${block} --fpo $<TARGET_FILE:fpo>
                --store ${store} --work ${work} --source ${PROJECT_SOURCE_DIR})
    elseif(kind STREQUAL "jobs-file")
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} run-jobs-file ${path} --block ${block}
                --fpo $<TARGET_FILE:fpo> --work ${work})
    else()
      if(kind STREQUAL "c")
        set(source ${snippets}/${block}.c)
      else()
        set(source ${snippets}/${block}.cpp)
      endif()
      set(target fpo_readme_${name}_${block})
      add_executable(${target} ${source})
      target_link_libraries(${target} PRIVATE fpo::runtime fpo::warnings)
      # An example may name a value only to show it (`auto film = ...`).
      target_compile_options(${target} PRIVATE -Wno-unused-variable -Wno-unused-but-set-variable)
      set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                            C_EXTENSIONS OFF CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      add_test(NAME ${test}
        COMMAND ${Python3_EXECUTABLE} ${harness} run-program ${path} --name ${block}
                --program $<TARGET_FILE:${target}> --store ${store} --work ${work})
    endif()
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED readme_store LABELS readme)
  endforeach()
endfunction()

while(example_files)
  list(POP_FRONT example_files file name)
  fpo_readme_examples(${file} ${name})
endwhile()
