# The OpenFOAM pipeline of the paper's isolated-baffle study (data/pipelines/openfoam-baffle/).
# baffle_pipeline_unit: its case generator and post-processor on canned files (no OpenFOAM; every
# test run). openfoam_coarse_case (label `openfoam`): one coarse case end to end with Debian's
# OpenFOAM (scripts/setup.sh installs it; about a minute on one core), the lift checked against
# thin-aerofoil theory; it fails, never skips, when OpenFOAM is missing.
set(PANTOPT_PIPELINE_DIR ${PROJECT_SOURCE_DIR}/data/pipelines/openfoam-baffle)
add_test(NAME baffle_pipeline_unit
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/baffle_pipeline_test.py
                 ${PANTOPT_PIPELINE_DIR})
set_tests_properties(baffle_pipeline_unit PROPERTIES TIMEOUT 60)
add_test(NAME openfoam_coarse_case
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/coarse_case_test.py ${PANTOPT_PIPELINE_DIR}
                 $<TARGET_FILE:pantopt> ${CMAKE_CURRENT_BINARY_DIR}/coarse_case)
# About 45 s (10 s of CPU) on an idle machine; the timeout leaves room for a loaded one.
set_tests_properties(openfoam_coarse_case PROPERTIES LABELS openfoam TIMEOUT 900)
