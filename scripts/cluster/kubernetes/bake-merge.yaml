# The merge after the shards (Kubernetes has no dependency between Jobs: apply this once
#   kubectl wait --for=condition=complete job/tessera-bake-shards --timeout=24h
# has returned). Writes /data/scene.tpk, byte-identical to a single-process bake.
apiVersion: batch/v1
kind: Job
metadata:
  name: tessera-bake-merge
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: IMAGE
          command: ["/bin/sh", "-c"]
          args:
            - exec tessera-bake merge /data/parts/part-0.tpk /data/parts/part-1.tpk /data/parts/part-2.tpk --out /data/scene.tpk
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: tessera-data}
