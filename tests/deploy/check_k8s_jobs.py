#!/usr/bin/env python3
"""Schema test of the Kubernetes Indexed Job manifests (deploy/k8s, issue 22).

No cluster runs here, so each manifest is checked against the fields of the batch/v1 Job schema
it uses, as the API server's strict field validation would: unknown fields are errors, every
required field is there with its type, and Indexed-Job rules hold (completionMode Indexed,
completions >= 1, restartPolicy Never or OnFailure, every volumeMount names a declared volume).
Then what `sas` needs: the command runs one chunk of a manifest without --index (the index
comes from $JOB_COMPLETION_INDEX), and the campaign Job's completions equals the bundled
campaign's chunk count (loadings x chunks_per_loading). Exit 0 and "N passed, 0 failed".
"""
import re
import sys

import yaml

INT, STR, BOOL = int, str, bool
# The schema's fields used here: name -> type, or a nested dict, or [item schema].
RESOURCES = {"requests": {"cpu": STR, "memory": STR}, "limits": {"cpu": STR, "memory": STR}}
CONTAINER = {
    "name": STR, "image": STR, "command": [STR], "args": [STR],
    "env": [{"name": STR, "value": STR}],
    "resources": RESOURCES,
    "volumeMounts": [{"name": STR, "mountPath": STR, "readOnly": BOOL}],
}
POD_SPEC = {
    "restartPolicy": STR, "terminationGracePeriodSeconds": INT, "containers": [CONTAINER],
    "volumes": [{"name": STR, "persistentVolumeClaim": {"claimName": STR, "readOnly": BOOL}}],
}
METADATA = {"name": STR, "labels": {"*": STR}}
JOB = {
    "apiVersion": STR, "kind": STR, "metadata": METADATA,
    "spec": {
        "completionMode": STR, "completions": INT, "parallelism": INT, "backoffLimit": INT,
        "backoffLimitPerIndex": INT, "maxFailedIndexes": INT, "activeDeadlineSeconds": INT,
        "ttlSecondsAfterFinished": INT,
        "template": {"metadata": METADATA, "spec": POD_SPEC},
    },
}
REQUIRED = ["apiVersion", "kind", "metadata.name", "spec.completionMode", "spec.completions",
            "spec.template.spec.restartPolicy", "spec.template.spec.containers"]


def check(value, schema, path, errors):
    if isinstance(schema, dict):
        if not isinstance(value, dict):
            errors.append(f"{path}: expected a mapping")
            return
        for key, item in value.items():
            sub = schema.get(key, schema.get("*"))
            if sub is None:
                errors.append(f"{path}.{key}: unknown field")
            else:
                check(item, sub, f"{path}.{key}", errors)
    elif isinstance(schema, list):
        if not isinstance(value, list) or not value:
            errors.append(f"{path}: expected a non-empty list")
            return
        for i, item in enumerate(value):
            check(item, schema[0], f"{path}[{i}]", errors)
    elif not isinstance(value, schema) or (schema is INT and isinstance(value, bool)):
        errors.append(f"{path}: expected {schema.__name__}, got {value!r}")


def get(document, dotted):
    for part in dotted.split("."):
        if not isinstance(document, dict) or part not in document:
            return None
        document = document[part]
    return document


def job_errors(document, subcommand):
    errors = []
    check(document, JOB, "", errors)
    for field in REQUIRED:
        if get(document, field) is None:
            errors.append(f"{field}: required")
    if errors:
        return errors
    if document["apiVersion"] != "batch/v1" or document["kind"] != "Job":
        errors.append("apiVersion/kind must be batch/v1 Job")
    spec = document["spec"]
    if spec["completionMode"] != "Indexed":
        errors.append("spec.completionMode must be Indexed")
    if spec["completions"] < 1 or spec.get("parallelism", 1) < 1:
        errors.append("spec.completions and parallelism must be >= 1")
    pod = spec["template"]["spec"]
    if pod["restartPolicy"] not in ("Never", "OnFailure"):
        errors.append("restartPolicy must be Never or OnFailure for a Job")
    volumes = {v["name"] for v in pod.get("volumes", [])}
    for c in pod["containers"]:
        for mount in c.get("volumeMounts", []):
            if mount["name"] not in volumes:
                errors.append(f"volumeMount {mount['name']} names no volume")
        command = c["command"] + c.get("args", [])
        if command[:1 + len(subcommand)] != ["sas"] + subcommand or "--manifest" not in command:
            errors.append(f"container {c['name']}: command must be sas {' '.join(subcommand)} "
                          f"--manifest M, got {command}")
        if "--index" in command:
            errors.append("the index must come from $JOB_COMPLETION_INDEX, not --index")
    return errors


def campaign_chunks(pbtxt):
    text = open(pbtxt).read()
    names = re.search(r"names:\s*\[([^\]]*)\]", text).group(1)
    loadings = len([n for n in names.split(",") if n.strip()])
    per_loading = int(re.search(r"^chunks_per_loading:\s*(\d+)", text, re.M).group(1))
    return loadings * per_loading


def main(source_dir):
    passed = failed = 0
    cases = [("deploy/k8s/survey-job.yaml", ["survey"], None),
             ("deploy/k8s/campaign-job.yaml", ["campaign", "run"],
              "config/campaigns/c11_sea_states.pbtxt")]
    for manifest, subcommand, campaign in cases:
        document = yaml.safe_load(open(f"{source_dir}/{manifest}"))
        errors = job_errors(document, subcommand)
        if campaign and not errors:
            chunks = campaign_chunks(f"{source_dir}/{campaign}")
            if document["spec"]["completions"] != chunks:
                errors.append(f"spec.completions is {document['spec']['completions']}, "
                              f"{campaign} has {chunks} chunks")
        # The checker itself: an unknown field and a missing one must be caught.
        broken = yaml.safe_load(open(f"{source_dir}/{manifest}"))
        broken["spec"]["completionMod"] = broken["spec"].pop("completionMode")
        if not any("completionMod: unknown field" in e for e in job_errors(broken, subcommand)):
            errors.append("the checker missed an unknown field")
        for error in errors:
            print(f"{manifest}: {error}")
        passed, failed = (passed + 1, failed) if not errors else (passed, failed + 1)
        print(f"{manifest}: {'ok' if not errors else 'FAILED'}")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
