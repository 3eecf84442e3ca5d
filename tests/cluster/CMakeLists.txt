# The sharded bake on a real Slurm cluster: a one-node cluster started by the test itself
# (scripts/cluster/slurm-local), the chain submitted by scripts/cluster/slurm-bake, the
# merged package compared byte for byte with the single-process bake. Skips (status 77)
# only where Slurm cannot run: its packages missing or not root.
add_test(NAME slurm_sharded_bake
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sharded_bake_test.sh
          ${CMAKE_BINARY_DIR}/bin/tessera-bake ${CMAKE_BINARY_DIR}/test-output/slurm)
# RUN_SERIAL: its shard tasks take the machine's CPUs, and slurmd's job steps are timed.
set_tests_properties(slurm_sharded_bake PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
