#!/usr/bin/env bash
# slurm_sharded_bake_test.sh TESSERA_BAKE WORKDIR
# On a one-node Slurm cluster, the whole chain for a small synthetic capture: densify as
# 3 shards, fuse, bake as 3 shards, merge; then the same in one process, and the dense
# points and the package must be byte-identical. Then deletes one part and the output and
# reruns the chain: only that shard is baked again (the depth maps are kept), and the result
# is the same bytes. Last, a chain whose bake fails writes nothing and names the shard.
set -euo pipefail
bake=$1
work=$2
here=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cluster=$work/cluster

cleanup() { bash "$here/scripts/cluster/slurm-local" stop "$cluster" >/dev/null 2>&1 || true; }
trap cleanup EXIT

step() { echo "== $*"; }
check() { if ! eval "$1"; then echo "FAILED: $2" >&2; exit 1; fi; }

step "start a one-node Slurm cluster"
status=0
env_line=$(bash "$here/scripts/cluster/slurm-local" start "$cluster" --cpus 2) || status=$?
if [ "$status" -eq 77 ]; then echo "SKIPPED: Slurm cannot run on this machine (see above)"; exit 77; fi
[ "$status" -eq 0 ] || { echo "FAILED: the cluster did not start" >&2; tail -n 20 "$cluster"/log/*.log >&2 || true; exit 1; }
eval "$env_line"

step "synthetic capture"
"$bake" synth --out "$work/capture" --views 7 --test-views 2 --size 192x128 --samples 1 >/dev/null
options=(--superpixel-size 16 --holdout every8)
densify_args="--holdout every8 --max-size 0"

# The chain first: the package records the capture's path, so both bakes use the same one.
step "the whole chain on Slurm: densify as 3 shards, fuse, bake as 3 shards, merge"
start=$(date +%s%N)
bash "$here/scripts/cluster/slurm-bake" "$work/capture" --out "$work/sharded.tpk" --shards 3 --cpus 1 \
  --densify --densify-args "$densify_args" --tessera-bake "$bake" --wait -- "${options[@]}"
chain_ms=$((($(date +%s%N) - start) / 1000000))
cp "$work/capture/dense/points.ply" "$work/sharded-points.ply"
cp "$work/capture/dense/points.ply.vis" "$work/sharded-points.ply.vis"
for i in 0 1 2; do
  check 'grep -q "shard $i/3" "$work/sharded.tpk.parts/logs/shard-$i.log"' "shard $i's log names its shard"
  check 'grep -q "densify shard $i/3" "$work/sharded.tpk.parts/logs/densify-$i.log"' "densify shard $i's log names it"
done

step "the same in one process: densify, bake"
mv "$work/capture/dense" "$work/chain-dense"  # kept for the rerun, times and all
start=$(date +%s%N)
# shellcheck disable=SC2086
"$bake" --quiet densify "$work/capture" $densify_args
"$bake" --quiet bake "$work/capture" --out "$work/single.tpk" "${options[@]}"
single_ms=$((($(date +%s%N) - start) / 1000000))
check 'cmp "$work/capture/dense/points.ply" "$work/sharded-points.ply"' "the fused points differ from one densify's"
check 'cmp "$work/capture/dense/points.ply.vis" "$work/sharded-points.ply.vis"' "the fused visibility differs"
check 'cmp "$work/single.tpk" "$work/sharded.tpk"' "the merged package differs from the single-process bake"
echo "single process ${single_ms} ms, Slurm chain of 3 + 1 + 3 + 1 jobs ${chain_ms} ms (scheduling included)"
rm -rf "$work/capture/dense"
mv "$work/chain-dense" "$work/capture/dense"

step "rerun after losing one part: only that shard is baked again"
rm "$work/sharded.tpk" "$work/sharded.tpk.parts/part-1.tpk"
bash "$here/scripts/cluster/slurm-bake" "$work/capture" --out "$work/sharded.tpk" --shards 3 --cpus 1 \
  --densify --densify-args "$densify_args" --tessera-bake "$bake" --wait -- "${options[@]}"
check 'grep -q "already there" "$work/sharded.tpk.parts/logs/densify-0.log"' "densify shard 0 swept again"
check 'grep -q "not baked again" "$work/sharded.tpk.parts/logs/shard-0.log"' "shard 0 was baked again"
check '! grep -q "not baked again" "$work/sharded.tpk.parts/logs/shard-1.log"' "shard 1 was not baked again"
check 'cmp "$work/single.tpk" "$work/sharded.tpk"' "the rerun's package differs"

step "a failing shard: no output, an error naming the shard"
rm -rf "$work/failing.tpk" "$work/failing.tpk.parts"
status=0
bash "$here/scripts/cluster/slurm-bake" "$work/capture" --out "$work/failing.tpk" --shards 3 --cpus 1 \
  --tessera-bake "$bake" --wait -- "${options[@]}" --max-image-pixels 100 2>"$work/failing.err" || status=$?
check '[ "$status" -ne 0 ]' "the chain with a failing bake exited 0"
check '[ ! -e "$work/failing.tpk" ]' "a failed chain wrote its output"
check 'grep -q "shard 0/3 failed" "$work/failing.err"' "the error names the failed shard"
check 'grep -q "max-image-pixels" "$work/failing.err"' "the error shows the end of the shard's log"
echo "PASSED"
