# Tests against a real Slurm (label `slurm`): the fixture `slurm` starts a one-node cluster on
# localhost under the build tree (start_slurm.sh: munged, slurmctld, slurmd; no systemd, no
# accounting) and stops it after (stop_slurm.sh). The tests get SLURM_CONF and take the cluster one
# at a time (RESOURCE_LOCK). They need root and `slurmctld slurmd slurm-client munge`
# (scripts/setup.sh installs them); a cluster that cannot start fails the fixture, loudly.
set(PANTOPT_SLURM_DIR ${CMAKE_CURRENT_BINARY_DIR}/cluster)
add_test(NAME slurm_cluster_start
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/start_slurm.sh ${PANTOPT_SLURM_DIR})
set_tests_properties(slurm_cluster_start PROPERTIES FIXTURES_SETUP slurm LABELS slurm TIMEOUT 60
                                                    RESOURCE_LOCK slurm_cluster)
add_test(NAME slurm_cluster_stop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_slurm.sh ${PANTOPT_SLURM_DIR})
set_tests_properties(slurm_cluster_stop PROPERTIES FIXTURES_CLEANUP slurm LABELS slurm TIMEOUT 60
                                                   RESOURCE_LOCK slurm_cluster)

add_executable(test_slurm slurm_campaign_test.cpp)
target_link_libraries(test_slurm PRIVATE pantopt::doe pantopt::core pantopt_test_support
                                         GTest::gtest_main pantopt_warnings)
gtest_discover_tests(test_slurm DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS slurm FIXTURES_REQUIRED slurm
                                RESOURCE_LOCK slurm_cluster
                                ENVIRONMENT SLURM_CONF=${PANTOPT_SLURM_DIR}/slurm.conf)

# The campaign file's slurm keys and the refusals that need no cluster: in every test run.
pantopt_test(test_slurm_config SOURCES slurm_config_test.cpp LIBS pantopt::doe)
