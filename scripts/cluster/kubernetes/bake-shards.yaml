# The sharded bake as a Kubernetes Indexed Job: N pods, pod I runs shard I/N.
# Not tested here (the tested chain is Slurm's, tests/cluster); see README "Baking on a
# cluster". Before applying: an image with tessera-bake on its PATH (the IMAGE below), a
# ReadWriteMany volume claim "tessera-data" holding the capture under /data/capture, and
# the same shard count in `completions` and in the command (3 here).
apiVersion: batch/v1
kind: Job
metadata:
  name: tessera-bake-shards
spec:
  completionMode: Indexed   # each pod gets JOB_COMPLETION_INDEX = 0..completions-1
  completions: 3
  parallelism: 3
  backoffLimitPerIndex: 2   # a failed shard is retried on its own (Kubernetes >= 1.29)
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: IMAGE
          resources:
            requests: {cpu: "2", memory: 4Gi}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              part=/data/parts/part-${JOB_COMPLETION_INDEX}.tpk;
              mkdir -p /data/parts;
              if tessera-bake info --verify "$part" >/dev/null 2>&1; then exit 0; fi;
              exec tessera-bake bake /data/capture --shard "${JOB_COMPLETION_INDEX}/3"
              --out "$part" --threads 2
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: tessera-data}
