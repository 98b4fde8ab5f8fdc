# GameComic on Kubernetes: an Indexed Job whose pods each make one shard of the manifest
# (JOB_COMPLETION_INDEX is the shard; --shards must equal completions), then a Job for the
# library, applied once the first has completed (deploy/README.md). Both mount one volume that
# holds the manifest, the logs it names and the output. Change the image, the claim, the
# manifest's path and the shard count (completions and --shards together) to fit.
apiVersion: batch/v1
kind: Job
metadata:
  name: gamecomic
  labels: {app.kubernetes.io/name: gamecomic, app.kubernetes.io/component: books}
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2   # a failed shard is retried alone; finished sessions are skipped
  maxFailedIndexes: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: gamecomic
          image: gamecomic:latest
          args: ["batch", "/data/sessions.toml", "-o", "/data/out", "--shards", "8", "--jobs", "1"]
          resources:
            requests: {cpu: "1", memory: 1Gi}
            limits: {memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: gamecomic-data}
---
apiVersion: batch/v1
kind: Job
metadata:
  name: gamecomic-gallery
  labels: {app.kubernetes.io/name: gamecomic, app.kubernetes.io/component: library}
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: gallery
          image: gamecomic:latest
          args: ["gallery", "/data/out"]
          resources:
            requests: {cpu: "1", memory: 256Mi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: gamecomic-data}
