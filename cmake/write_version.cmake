# Writes the version source of seastrip_core: the project version and `git describe` of the
# checkout at build time. Run by the `seastrip_version` target at every build (cmake -P); the
# output is rewritten only when its text changes, so an unchanged checkout rebuilds nothing.
# Inputs: SOURCE_DIR, OUTPUT, VERSION (the project version), TEMPLATE.
set(SEASTRIP_GIT_DESCRIBE "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --tags --always --dirty
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE describe RESULT_VARIABLE status
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(status EQUAL 0 AND NOT describe STREQUAL "")
    set(SEASTRIP_GIT_DESCRIBE "${describe}")
  endif()
endif()
set(SEASTRIP_VERSION "${VERSION}")
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
