# The one way to register a test or a benchmark with CTest (tests/ and bench/).
#
# starcal_add_test(<name> [DIR <dir>] [MAIN <file>] [SOURCES <files...>] [LIBS <targets...>]
#                  [INCLUDES <dirs...>] [DEFINES <defs...>] [DEPENDS <targets...>]
#                  [LABELS <labels...>] [TIMEOUT <s>] [ARGS <args...>] [SCRIPT <file>] [COMMAND <cmd...>]
#                  [SERIAL])
#
# - An executable <name> built from <dir>/<name>.cpp (DIR relative to the calling folder, default
#   "."; MAIN names another main source), linked with starcal_core, starcal_flags, Qt6::Test and
#   Qt6::Core plus LIBS, run as `<name> ARGS...`. A missing source fails the configure step.
# - SCRIPT: no executable; the test runs `python3 <dir>/<file> ARGS...` (Python 3 is required).
# - COMMAND: no executable; the test runs that command as given (shell scripts of bench/).
# - Every test gets LABELS (default: unit), TIMEOUT (default 600 s), QT_QPA_PLATFORM=offscreen,
#   and STARCAL_SOURCE_DIR / STARCAL_BINARY_DIR as compile definitions. SERIAL: never run in parallel.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
function(starcal_add_test name)
  cmake_parse_arguments(T "SERIAL" "DIR;MAIN;TIMEOUT;SCRIPT"
                        "SOURCES;LIBS;INCLUDES;DEFINES;DEPENDS;LABELS;ARGS;COMMAND" ${ARGN})
  if(NOT T_DIR)
    set(T_DIR .)
  endif()
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/${T_DIR})
  if(T_SCRIPT)
    set(_cmd ${Python3_EXECUTABLE} ${_dir}/${T_SCRIPT} ${T_ARGS})
  elseif(T_COMMAND)
    set(_cmd ${T_COMMAND} ${T_ARGS})
  else()
    if(NOT T_MAIN)
      set(T_MAIN ${name}.cpp)
    endif()
    set(_sources ${_dir}/${T_MAIN})
    foreach(_s IN LISTS T_SOURCES)
      list(APPEND _sources ${_dir}/${_s})
    endforeach()
    add_executable(${name} ${_sources})
    target_link_libraries(${name} PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core ${T_LIBS})
    target_include_directories(${name} PRIVATE ${_dir} ${T_INCLUDES})
    target_compile_definitions(${name} PRIVATE STARCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}" ${T_DEFINES})
    set(_cmd ${name} ${T_ARGS})
  endif()
  if(T_DEPENDS AND TARGET ${name})
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  add_test(NAME ${name} COMMAND ${_cmd})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(T_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL ON)
  endif()
endfunction()
