# Renders one articula scene as a Kubernetes Indexed Job: the pod with index K (JOB_COMPLETION_INDEX,
# set by Kubernetes) renders the K-th of N contiguous chunks of the frames into a shared volume.
#
#   kubectl apply -f scripts/k8s/render-indexed-job.yaml
#   kubectl wait --for=condition=Complete --timeout=1h job/articula-walker
#
# N appears twice and must match: spec.completions and --shard-count (articula refuses to run
# when JOB_COMPLETION_INDEX is set without --shard-count). parallelism is how many pods run at once.
#
# Exit codes: 2 (bad input: the same on every node) fails the whole Job at once (FailJob); 3 (an
# environment failure, e.g. no GL context on that node) and anything else counts against the
# index's backoffLimitPerIndex and is retried in a new pod; a pod stopped by eviction or
# preemption (SIGTERM: articula ends between frames with 143) is retried without counting.
# Retries and reruns are cheap: --skip-existing keeps every frame already on the volume.
#
# Needs Kubernetes 1.29 or later (backoffLimitPerIndex: beta in 1.29, GA in 1.33; podFailurePolicy:
# GA in 1.31). On older clusters delete backoffLimitPerIndex and set backoffLimit (Job-wide).
#
# The image is yours to build: articula on PATH plus the scene and its meshes (here under
# /opt/articula, from this repository's scenes/ and assets/).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: articula-frames
spec:
  accessModes: [ReadWriteMany] # every pod writes into the same folder; needs e.g. NFS or CephFS
  # storageClassName: nfs
  resources:
    requests:
      storage: 10Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: articula-walker
spec:
  completionMode: Indexed
  completions: 8 # N: the number of shards (= --shard-count below)
  parallelism: 4 # pods at once
  backoffLimitPerIndex: 2 # retries of one shard before its index fails; the other indexes
  # still run, and the Job ends Failed with the failed ones in status.failedIndexes
  podFailurePolicy:
    rules:
      - action: FailJob # bad input: retrying cannot help
        onExitCodes:
          containerName: articula
          operator: In
          values: [2]
      - action: Ignore # evicted or preempted: retry, without counting it as a failure
        onPodConditions:
          - type: DisruptionTarget
  ttlSecondsAfterFinished: 86400
  template:
    spec:
      restartPolicy: Never # required by backoffLimitPerIndex and podFailurePolicy
      terminationGracePeriodSeconds: 60 # time to finish the frame in hand after SIGTERM
      containers:
        - name: articula
          image: registry.example.com/articula:latest
          command:
            - articula
            - render
            - /opt/articula/scenes/walker.yaml
            - --allow-path=/opt/articula/assets
            - --output=/frames/walker/frame_####.png
            - --size=1280x720
            - --shard-from-env
            - --shard-count=8 # N: the same as completions
            - --skip-existing
          resources:
            requests:
              cpu: "2" # one render thread and two PNG encoders
              memory: 1Gi
            limits:
              memory: 2Gi
          volumeMounts:
            - name: frames
              mountPath: /frames
      volumes:
        - name: frames
          persistentVolumeClaim:
            claimName: articula-frames
