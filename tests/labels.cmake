# The ctest labels of every test (docs/testing.md): exactly one kind
# (unit, contract or quality), plus `slow` for a test that takes more than
# about 5 s in a Release build.  A program or test that no rule names is
# `unit`.
#
# Read three ways: by tests/CMakeLists.txt when CMake configures (the labels
# of plain add_test tests, whose names are known then); by ctest, through a
# file generated beside each GoogleTest program's test list (the names of
# its tests are known only once the program is built); and as a script,
# `cmake -DVIGIL_CHECK_LABELS=<build dir> -DVIGIL_CTEST=<ctest> -P
# labels.cmake`, which fails when a registered test has not exactly one kind
# or is a slow unit test.

cmake_policy(VERSION 3.22)  # also when read by ctest or as a script
set(VIGIL_TEST_KINDS unit contract quality)

# vigil_label(<label> <program> [<test-name regex>]) gives <label> (a kind or
# `slow`) to every test of <program>, or to those whose name matches the
# regex.  <program> is a GoogleTest program's target, or a plain ctest test's
# name.  A kind given by test name overrides the program's kind.
function(vigil_label label program)
  if(NOT label IN_LIST VIGIL_TEST_KINDS AND NOT label STREQUAL slow)
    message(FATAL_ERROR "vigil_label: '${label}' for ${program} is neither "
                        "a kind (${VIGIL_TEST_KINDS}) nor slow")
  endif()
  if(ARGC GREATER 2)
    # Kept per program as "<label> <regex>" entries; ctest reads this file
    # once per folder, and reading it again adds nothing.
    set(patterns ${VIGIL_PATTERNS_${program}})
    if(NOT "${label} ${ARGV2}" IN_LIST patterns)
      list(APPEND patterns "${label} ${ARGV2}")
    endif()
    set(VIGIL_PATTERNS_${program} "${patterns}" PARENT_SCOPE)
  elseif(label STREQUAL slow)
    set(VIGIL_SLOW_${program} TRUE PARENT_SCOPE)
  elseif(DEFINED VIGIL_KIND_${program} AND
         NOT VIGIL_KIND_${program} STREQUAL label)
    message(FATAL_ERROR "vigil_label: ${program} is given two kinds, "
                        "${VIGIL_KIND_${program}} and ${label}")
  else()
    set(VIGIL_KIND_${program} ${label} PARENT_SCOPE)
  endif()
endfunction()

# vigil_test_labels(<out> <program> <test>) sets <out> to the labels of
# test <test> of <program>.
function(vigil_test_labels out program test)
  set(kind "${VIGIL_KIND_${program}}")
  set(pattern_kinds "")
  set(labels "")
  if(DEFINED VIGIL_SLOW_${program})
    set(labels slow)
  endif()
  foreach(entry IN LISTS VIGIL_PATTERNS_${program})
    string(FIND "${entry}" " " space)
    string(SUBSTRING "${entry}" 0 ${space} label)
    math(EXPR start "${space} + 1")
    string(SUBSTRING "${entry}" ${start} -1 regex)
    if("${test}" MATCHES "${regex}")
      if(label STREQUAL slow)
        set(labels slow)
      else()
        list(APPEND pattern_kinds ${label})
      endif()
    endif()
  endforeach()
  # Two patterns that give one test different kinds give it both: the check
  # below then names the test.
  if(pattern_kinds)
    list(REMOVE_DUPLICATES pattern_kinds)
    set(kind "${pattern_kinds}")
  elseif(kind STREQUAL "")
    set(kind unit)
  endif()
  set(${out} ${kind} ${labels} PARENT_SCOPE)
endfunction()

# vigil_label_tests(<program> <test>...) labels tests already registered
# with ctest (called by ctest, after a GoogleTest program's test list).
function(vigil_label_tests program)
  foreach(test IN LISTS ARGN)
    vigil_test_labels(labels ${program} "${test}")
    set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
  endforeach()
endfunction()

# --- The rules ---------------------------------------------------------------

# contract: the public entry points end to end (a solve through the library
# or the `vigil` command, checked by the verifier), the installed package,
# the example and the benchmark smoke runs.
vigil_label(contract solve_contract_test)
vigil_label(contract solver_behaviour_test)
vigil_label(contract solver_lifecycle_test)
vigil_label(contract edge_cases_test)
vigil_label(contract determinism_test)
vigil_label(contract reach_solve_test)
vigil_label(contract secure_shipped_test)
vigil_label(contract cli_test)
vigil_label(contract security_cli_test)
vigil_label(contract example.plan_with_custom_terms)
vigil_label(contract package.install)
vigil_label(contract package.configure_consumer)
vigil_label(contract package.build_consumer)
vigil_label(contract package.run_consumer)
vigil_label(contract bench.objective_smoke)
vigil_label(contract bench.solver_smoke)
vigil_label(contract bench.suite_smoke)
vigil_label(contract bench.suite_manifest)
# Real solves in programs that are otherwise unit tests: the peak memory of
# solves against the estimate, and the IPOPT peer's own solve.
vigil_label(contract memory_estimate_test "^MemoryEstimate\\.WithinAFactor")
vigil_label(contract ipopt_trajectory_nlp_test "^TrajectoryNlpTest\\.IpoptSolve")

# quality: how good the solutions are (the paper's experiments, the
# objective against IPOPT's, a large problem, the infeasibility verdicts on
# generated problems).
vigil_label(quality solver_paper_test)
vigil_label(quality solver_quality_test)
vigil_label(quality solver_scaling_test)
vigil_label(quality infeasibility_matrix_test)

# slow: more than about 5 s each in a Release build.  None is a unit test,
# so that `ctest -L unit` stays quick.
vigil_label(slow solver_paper_test "^PaperExperiments\\.Test[23]")
vigil_label(slow solver_scaling_test)
vigil_label(slow infeasibility_matrix_test "^InfeasibilityMatrix\\.NoFalseAlarm")
vigil_label(slow memory_estimate_test "^MemoryEstimate\\.WithinAFactor")
vigil_label(slow determinism_test "^Scenarios/Determinism\\..*paper/test1")
vigil_label(slow ipopt_trajectory_nlp_test "^TrajectoryNlpTest\\.IpoptSolve")
vigil_label(slow example.plan_with_custom_terms)
vigil_label(slow package.build_consumer)

# --- The check ---------------------------------------------------------------

# Names of the tests that `ctest -N <args>` lists in build folder <dir>.
function(_vigil_listed_tests out dir)
  # -FA: no fixture set-up tests added to those the labels select.
  execute_process(COMMAND ${VIGIL_CTEST} --test-dir ${dir} -N -FA .* ${ARGN}
                  OUTPUT_VARIABLE listing RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "ctest -N ${ARGN} failed in ${dir}")
  endif()
  string(REGEX MATCHALL "Test +#[0-9]+: [^\n]*" lines "${listing}")
  list(TRANSFORM lines REPLACE "^Test +#[0-9]+: " "")
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

# Fails naming every test with no kind or with two, and every slow unit test.
function(vigil_check_labels dir)
  list(JOIN VIGIL_TEST_KINDS "|" any)
  list(JOIN VIGIL_TEST_KINDS ", " names)
  _vigil_listed_tests(all ${dir})
  _vigil_listed_tests(unkinded ${dir} -LE "^(${any})$")
  set(problems "")
  foreach(test IN LISTS unkinded)
    string(APPEND problems "\n  no kind: ${test}")
  endforeach()
  set(kinds ${VIGIL_TEST_KINDS})
  while(kinds)
    list(POP_FRONT kinds first)
    foreach(second IN LISTS kinds)
      _vigil_listed_tests(both ${dir} -L "^${first}$" -L "^${second}$")
      foreach(test IN LISTS both)
        string(APPEND problems "\n  ${first} and ${second}: ${test}")
      endforeach()
    endforeach()
  endwhile()
  _vigil_listed_tests(slow_units ${dir} -L "^unit$" -L "^slow$")
  foreach(test IN LISTS slow_units)
    string(APPEND problems "\n  unit and slow: ${test}")
  endforeach()
  if(problems)
    message(FATAL_ERROR "tests without exactly one of the kinds ${names}, "
                        "or slow unit tests (tests/labels.cmake):${problems}")
  endif()
  list(LENGTH all count)
  message(STATUS "${count} tests, each with exactly one kind")
endfunction()

if(DEFINED VIGIL_CHECK_LABELS)
  vigil_check_labels(${VIGIL_CHECK_LABELS})
endif()
