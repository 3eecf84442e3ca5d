# The sharded bake on a real Slurm cluster: a one-node cluster started by the test itself
# (scripts/cluster/slurm-local), the chain submitted by scripts/cluster/slurm-bake, the
# merged package compared byte for byte with the single-process bake. Skips (status 77)
# only where Slurm cannot run: its packages missing or not root.
#
# The cluster's folder is at least 200 characters deep, as it is from a clone deep in a home
# folder: what the daemons put there must not depend on a short path (a Unix socket's path
# is limited to 108 bytes).
set(slurm_work ${CMAKE_BINARY_DIR}/test-output/slurm)
string(LENGTH "${slurm_work}" slurm_work_length)
if(slurm_work_length LESS 200)
  math(EXPR slurm_padding_length "200 - ${slurm_work_length}")
  string(REPEAT "d" ${slurm_padding_length} slurm_padding)
  set(slurm_work ${slurm_work}/${slurm_padding})
endif()
add_test(NAME slurm_sharded_bake
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sharded_bake_test.sh
          ${CMAKE_BINARY_DIR}/bin/tessera-bake ${slurm_work})
# RUN_SERIAL: its shard tasks take the machine's CPUs, and slurmd's job steps are timed.
set_tests_properties(slurm_sharded_bake PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
