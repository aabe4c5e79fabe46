# slurm/campaign: a 4-dive campaign through a one-node Slurm started by the test itself
# (munged, slurmctld, slurmd on localhost; needs root, skipped without) and run locally, the
# products compared byte for byte. RUN_SERIAL: the node's two CPUs are the machine's.
add_test(NAME slurm/campaign
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm.sh $<TARGET_FILE:auvmag>
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/slurm_campaign)
set_tests_properties(slurm/campaign PROPERTIES TIMEOUT 900 LABELS slurm SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)
