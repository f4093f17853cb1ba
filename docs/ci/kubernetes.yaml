# glint port check, sharded over N pods, as a Kubernetes Indexed Job (docs/ci/README.md).
# Apply in order: the volume, the check (N pods, JOB_COMPLETION_INDEX = K - 1), then, once it
# has finished (`kubectl wait --for=condition=complete job/glint-port-check`, or failed), the
# merge:
#   kubectl apply -f kubernetes.yaml -l part=check     (the claim and the Indexed Job)
#   kubectl wait --for=condition=complete --timeout=30m job/glint-port-check
#   kubectl apply -f kubernetes.yaml -l part=merge
# The image is docs/ci/Dockerfile's (glint installed, the goldens and scenes in /opt/glint);
# replace the candidate line with your port's renders and set N in three places:
# completions, parallelism and SHARDS. Every pod writes its report part
# (report-K-of-N.json and its scenes' images) and JUnit into the shared volume; the merge
# exits 1 (the Job fails) when a part is missing or a scene failed.
# tests/ci/run_ci.py runs these Jobs in order on one machine (ctest "ci: ...").
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: glint-reports
  labels: {part: check}
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-port-check
  labels: {part: check}
spec:
  completionMode: Indexed
  completions: 3
  parallelism: 3
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: check
          image: registry.example.com/glint-check:0.1
          env:
            - name: SHARDS
              value: "3"
            - name: GLINT_SOURCE
              value: /opt/glint
            - name: REPORTS
              value: /reports
          command:
            - bash
            - -c
            - |
              set -euo pipefail
              k=$((JOB_COMPLETION_INDEX + 1))
              # Every pod names its candidate alike (a relative path in its own folder): the
              # candidate as named is part of the run identity that lets the parts merge.
              cd "$(mktemp -d)"
              "$GLINT_SOURCE/docs/ci/candidate.sh" "$GLINT_SOURCE" candidate "$k/$SHARDS"
              mkdir -p "$REPORTS/junit"
              glint port check --candidate candidate --golden "$GLINT_SOURCE/golden" \
                --shard "$k/$SHARDS" --report "$REPORTS/report" --junit "$REPORTS/junit/port-$k.xml"
          volumeMounts:
            - name: reports
              mountPath: /reports
      volumes:
        - name: reports
          persistentVolumeClaim:
            claimName: glint-reports
---
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-report-merge
  labels: {part: merge}
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/glint-check:0.1
          env:
            - name: REPORTS
              value: /reports
          command:
            - bash
            - -c
            - glint report merge "$REPORTS/report" -o "$REPORTS/merged"
          volumeMounts:
            - name: reports
              mountPath: /reports
      volumes:
        - name: reports
          persistentVolumeClaim:
            claimName: glint-reports
