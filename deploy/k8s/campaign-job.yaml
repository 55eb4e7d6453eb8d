# A polar campaign (sas campaign) on Kubernetes as an Indexed Job: one pod per campaign chunk
# (every loading's survey chunks under one index); the pod's chunk is $JOB_COMPLETION_INDEX,
# which Kubernetes sets and `sas campaign run` reads when --index is not given.
#
# Before: on the shared volume (mounted at /data in every pod, the same path the plan holds),
#   sas campaign plan --campaign /data/campaigns/c11_sea_states.pbtxt --out /data/c11
# and set `completions` below to the plan's chunk count (16 for c11_sea_states: 2 loadings x 8).
# After the Job completes:
#   sas campaign merge --manifest /data/c11/campaign.json --out /data/c11_sea_states.pb
#
# A deleted or evicted pod gets SIGTERM: sas stops after the runs in progress and keeps them;
# the retried pod continues its chunk, and a pod whose chunk is complete exits at once.
apiVersion: batch/v1
kind: Job
metadata:
  name: sas-campaign
  labels:
    app.kubernetes.io/name: sas-campaign
spec:
  completionMode: Indexed
  completions: 16           # = the plan's chunks
  parallelism: 8            # pods at a time
  backoffLimitPerIndex: 3   # retries of one chunk (Kubernetes >= 1.29; else use backoffLimit)
  template:
    metadata:
      labels:
        app.kubernetes.io/name: sas-campaign
    spec:
      restartPolicy: Never
      terminationGracePeriodSeconds: 300  # time for the runs in progress to finish
      containers:
        - name: campaign
          image: registry.example.org/shipatsea/sas:0.1.0  # deploy/container, with tools/sas
          command: ["sas", "campaign", "run", "--manifest", "/data/c11/campaign.json",
                    "--threads", "2"]
          env:
            - name: SAS_CACHE_DIR  # one hydrodynamic database for every pod (written atomically)
              value: /data/cache
          resources:
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: sas-campaign-data  # ReadWriteMany
