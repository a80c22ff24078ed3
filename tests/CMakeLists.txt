# Unit tests (GoogleTest): tests/unit/<component>_<name>.cc links compax_<component>.
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cc)
foreach(src ${UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_.*" "" component ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE compax_${component} GTest::gtest)
  add_test(NAME unit.${name} COMMAND ${name})
  set_tests_properties(unit.${name} PROPERTIES LABELS "unit"
    ENVIRONMENT "COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()

# Integration tests (pytest on Debian's /usr/bin/python3) drive the compax executable.
set(PYTEST /usr/bin/python3 -m pytest -q -p no:cacheprovider)
file(GLOB PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/test_*.py)
# A test or parameter marked @pytest.mark.study (a second mesh size, a longer variant) runs only
# under the label `study`, as study.<name>_marked, so that the default suite stays within its budget.
foreach(src ${PY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME integration.${name} COMMAND ${PYTEST} -m "not study" ${src})
  set_tests_properties(integration.${name} PROPERTIES LABELS "integration"
    ENVIRONMENT "COMPAX_EXE=$<TARGET_FILE:compax>;COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1")
  file(STRINGS ${src} marked REGEX "mark\\.study")
  if(marked)
    add_test(NAME study.${name}_marked COMMAND ${PYTEST} -s -m study ${src})
    set_tests_properties(study.${name}_marked PROPERTIES LABELS "study" TIMEOUT 7200
      ENVIRONMENT "COMPAX_EXE=$<TARGET_FILE:compax>;COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1")
  endif()
endforeach()
# The two longest tests (about 8 and 6 minutes alone) start first, one per core, so that ctest -j2
# overlaps them with each other and the rest.
set_tests_properties(integration.test_case2 PROPERTIES COST 1000)
set_tests_properties(integration.test_case2_brittle PROPERTIES COST 900)

# Stability stress cases (tests/stress): all of them under the label `stress`, every short one (all but
# the two brittle/ductile contrast cases) in the default suite.
set(STRESS ${CMAKE_CURRENT_SOURCE_DIR}/stress/test_stability.py)
add_test(NAME stress.test_stability COMMAND ${PYTEST} ${STRESS})
set_tests_properties(stress.test_stability PROPERTIES LABELS "stress"
  ENVIRONMENT "COMPAX_EXE=$<TARGET_FILE:compax>;COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1;COMPAX_STRESS=all")
add_test(NAME integration.test_stability_quick COMMAND ${PYTEST} ${STRESS})
set_tests_properties(integration.test_stability_quick PROPERTIES LABELS "integration"
  ENVIRONMENT "COMPAX_EXE=$<TARGET_FILE:compax>;COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1;COMPAX_STRESS=quick")

# Long studies (tests/study): ctest label `study`, not in the default suite (./test.sh -L study).
file(GLOB STUDY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/study/test_*.py)
foreach(src ${STUDY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME study.${name} COMMAND ${PYTEST} -s ${src})
  set_tests_properties(study.${name} PROPERTIES LABELS "study" TIMEOUT 7200
    ENVIRONMENT "COMPAX_EXE=$<TARGET_FILE:compax>;COMPAX_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()
