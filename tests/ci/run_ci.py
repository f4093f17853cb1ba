#!/usr/bin/env python3
"""tests/ci/run_ci.py ENGINE FILE --source SRC --work WORK [options] -- runs a CI file's jobs on
this machine, in the order and with the environment its engine gives them.

ENGINE is github (a GitHub Actions workflow), gitlab (a .gitlab-ci.yml) or kubernetes (Job
manifests). The file is parsed with python3-yaml; every job runs, in dependency order (needs,
stages, the order of the manifests), its matrix or parallel instances side by side as the
engine runs them, each in a workspace of its own that starts as a copy of SRC (the checkout:
git's tracked and untracked, not ignored files). What the engines do besides running shell
steps is done here the way they document it:
  github   actions/checkout (the copy), actions/upload-artifact and download-artifact (name or
           pattern, path; an upload's root is the least common ancestor of its paths),
           ${{ matrix.X }}, ${{ env.X }}, ${{ vars.X }} (from --var), if: always(),
           GITHUB_PATH, GITHUB_ENV, RUNNER_TEMP, shell: bash (bash -eo pipefail);
  gitlab   stages, needs, parallel: N (CI_NODE_INDEX 1..N, CI_NODE_TOTAL), variables (and
           --var as CI/CD variables), artifacts:paths and when, the artifacts of the jobs a
           job needs unpacked into its project folder (CI_PROJECT_DIR), when: always,
           artifacts:reports:junit (each file must parse as XML);
  kubernetes  PersistentVolumeClaims as folders, Jobs (Indexed: completions instances with
           JOB_COMPLETION_INDEX, parallelism at once) with the container's env and command;
           the image's contents come from --image-path IMAGE_PATH=DIR (an env value under
           IMAGE_PATH, like a volume's mountPath, is mapped to the local folder) and
           --image-bin DIR (put first on PATH: the image's installed glint).
What is not done: containers (the jobs run on this host, which is the image's Debian 12),
network fetches other than file:// (--var GLINT_DEB_URL=file://... stands for a release).

--lost K: after the whole run, the last job (the merge) runs once more without what shard K
delivered (its artifacts, or for kubernetes its report part and JUnit in the volume), as when
that job's upload was lost; it must fail, saying INCOMPLETE.

Exit 0 when every job succeeded (and, with --lost, the rerun failed as it must); 1 otherwise.
Prints one line per job instance, and "merged report: PATH" for the last job's merged report.
"""
import argparse
import concurrent.futures
import fnmatch
import itertools
import os
import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml


def copy_source(src, dst):
    files = subprocess.run(["git", "-C", str(src), "ls-files", "-co", "--exclude-standard", "-z"],
                           capture_output=True, check=True).stdout.split(b"\0")
    for f in files:
        if not f:
            continue
        rel = f.decode()
        s = src / rel
        if not s.is_file():
            continue
        d = dst / rel
        d.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(s, d)


def copy_into(src, dst):
    """Copies a file or a folder's contents into folder dst."""
    dst.mkdir(parents=True, exist_ok=True)
    if src.is_dir():
        shutil.copytree(src, dst, dirs_exist_ok=True)
    else:
        shutil.copy2(src, dst / src.name)


def run_bash(script, cwd, env, log, flags=("-eo", "pipefail")):
    with open(log, "a") as out:
        r = subprocess.run(["bash", "--noprofile", "--norc", *flags, "-c", script], cwd=cwd,
                           env=env, stdout=out, stderr=subprocess.STDOUT)
    return r.returncode


def base_env(extra):
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("GITHUB_", "CI_", "RUNNER_", "JOB_COMPLETION_INDEX"))}
    env.update(extra)
    return env


class Ci:
    def __init__(self, args):
        self.src = pathlib.Path(args.source).resolve()
        self.work = pathlib.Path(args.work).resolve()
        self.vars = dict(v.split("=", 1) for v in args.var)
        self.lost = args.lost
        self.image_paths = dict(p.split("=", 1) for p in args.image_path)
        self.image_bin = args.image_bin
        self.results = []  # (job label, rc)

    def report(self, label, rc, log):
        self.results.append((label, rc))
        print(f"ci: {label}: {'ok' if rc == 0 else f'failed (exit {rc})'}  [{log}]", flush=True)


# ---------------------------------------------------------------------------- GitHub Actions

EXPR = re.compile(r"\$\{\{\s*(.*?)\s*\}\}")


def gh_eval(expr, ctx):
    expr = expr.strip()
    m = re.fullmatch(r"(matrix|env|vars|runner)\.([A-Za-z_][A-Za-z0-9_-]*)", expr)
    if m:
        value = ctx[m.group(1)].get(m.group(2), "")
        return str(value)
    if expr in ("always()", "success()", "failure()", "cancelled()"):
        return expr
    raise ValueError(f"expression not supported here: ${{{{ {expr} }}}}")


def gh_sub(text, ctx):
    return EXPR.sub(lambda m: gh_eval(m.group(1), ctx), str(text))


def gh_condition(cond, failed):
    if cond is None:
        return not failed
    c = EXPR.sub(lambda m: m.group(1), str(cond)).strip()
    if c == "always()":
        return True
    if c == "failure()":
        return failed
    if c in ("success()", ""):
        return not failed
    raise ValueError(f"condition not supported here: {cond}")


def lca(paths):
    parts = [p.parts for p in paths]
    common = []
    for level in zip(*parts):
        if len(set(level)) != 1:
            break
        common.append(level[0])
    return pathlib.Path(*common) if common else pathlib.Path("/")


class GitHub(Ci):
    def run(self, file):
        wf = yaml.safe_load(open(file))
        jobs = wf["jobs"]
        self.artifacts = self.work / "artifacts"
        self.artifacts.mkdir(parents=True, exist_ok=True)
        done, status = [], {}
        while len(done) < len(jobs):
            for name, job in jobs.items():
                needs = job.get("needs", [])
                needs = [needs] if isinstance(needs, str) else needs
                if name in done or any(n not in done for n in needs):
                    continue
                upstream_failed = any(status[n] != 0 for n in needs)
                if upstream_failed and not gh_condition(job.get("if"), True):
                    self.report(name, 1, "skipped: a needed job failed")
                    status[name] = 1
                else:
                    status[name] = self.run_job(name, job, wf.get("env", {}), upstream_failed)
                done.append(name)
        self.last = name
        return status

    def instances(self, job):
        matrix = (job.get("strategy") or {}).get("matrix")
        if not matrix:
            return [{}]
        keys = [k for k in matrix if k not in ("include", "exclude")]
        return [dict(zip(keys, combo)) for combo in itertools.product(*(matrix[k] for k in keys))]

    def run_job(self, name, job, wf_env, upstream_failed, drop=None, tag=""):
        instances = self.instances(job)
        with concurrent.futures.ThreadPoolExecutor(max_workers=len(instances)) as pool:
            rcs = list(pool.map(lambda m: self.run_instance(name, job, wf_env, m, upstream_failed,
                                                            drop, tag), instances))
        return max(rcs)

    def run_instance(self, name, job, wf_env, matrix, upstream_failed, drop, tag):
        label = name + ("" if not matrix else " (" + ", ".join(f"{k}={v}" for k, v in matrix.items()) + ")") + tag
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", label).strip("-")
        ws = self.work / "jobs" / slug
        shutil.rmtree(ws, ignore_errors=True)
        temp = self.work / "temp" / slug
        shutil.rmtree(temp, ignore_errors=True)
        ws.mkdir(parents=True)
        temp.mkdir(parents=True)
        log = self.work / f"{slug}.log"
        log.write_text("")
        path_file, env_file = temp / "github_path", temp / "github_env"
        path_file.write_text("")
        env_file.write_text("")
        ctx = {"matrix": matrix, "vars": self.vars, "runner": {"temp": str(temp)}, "env": {}}
        env = {}
        for source in (wf_env, job.get("env", {})):
            for k, v in source.items():
                ctx["env"] = {**env}
                env[k] = gh_sub(v, ctx)
        failed = False
        for i, step in enumerate(job["steps"]):
            if not gh_condition(step.get("if"), failed):
                continue
            ctx["env"] = dict(env)
            step_env = dict(env)
            for k, v in (step.get("env") or {}).items():
                step_env[k] = gh_sub(v, ctx)
            with open(log, "a") as out:
                out.write(f"--- step {i}: {gh_sub(step.get('name') or step.get('uses') or 'run', ctx)}\n")
            if "uses" in step:
                rc = self.action(step, ws, ctx, log, drop)
            else:
                extra_path = [l for l in path_file.read_text().splitlines() if l]
                for line in env_file.read_text().splitlines():
                    if "=" in line:
                        k, v = line.split("=", 1)
                        step_env[k] = v
                full = base_env({**step_env, "GITHUB_WORKSPACE": str(ws), "RUNNER_TEMP": str(temp),
                                 "GITHUB_PATH": str(path_file), "GITHUB_ENV": str(env_file),
                                 "CI": "true"})
                full["PATH"] = ":".join(list(reversed(extra_path)) + [full["PATH"]])
                script = gh_sub(step["run"], ctx)
                shell = step.get("shell")
                flags = ("-eo", "pipefail") if shell == "bash" else ("-e",)
                rc = run_bash(script, ws, full, log, flags)
            if rc != 0:
                failed = True
        self.report(label, 1 if failed else 0, log)
        return 1 if failed else 0

    def action(self, step, ws, ctx, log, drop):
        uses = step["uses"]
        w = {k: gh_sub(v, ctx) for k, v in (step.get("with") or {}).items()}
        if uses.startswith("actions/checkout@"):
            copy_source(self.src, ws)
            return 0
        if uses.startswith("actions/upload-artifact@"):
            name = w["name"]
            paths = [ws / p.strip() for p in w["path"].splitlines() if p.strip()]
            found = []
            for p in paths:
                found += [pathlib.Path(g) for g in sorted(map(str, ws.glob(str(p.relative_to(ws)))))]
            if not found:
                with open(log, "a") as out:
                    out.write(f"upload-artifact: no files for {w['path']!r}\n")
                return 0  # if-no-files-found: warn (the default)
            root = lca(found) if len(found) > 1 else (found[0] if found[0].is_dir() else found[0].parent)
            dest = self.artifacts / name
            shutil.rmtree(dest, ignore_errors=True)
            for f in found:
                rel = f.relative_to(root) if f != root else pathlib.Path(".")
                copy_into(f, dest / rel if f.is_dir() else (dest / rel).parent)
            return 0
        if uses.startswith("actions/download-artifact@"):
            target = ws / w.get("path", ".")
            names = sorted(p.name for p in self.artifacts.iterdir())
            if drop:
                names = [n for n in names if n != drop]
            if "name" in w:
                if w["name"] not in names:
                    with open(log, "a") as out:
                        out.write(f"download-artifact: no artifact {w['name']}\n")
                    return 1
                copy_into(self.artifacts / w["name"], target)
                return 0
            chosen = [n for n in names if fnmatch.fnmatch(n, w.get("pattern", "*"))]
            for n in chosen:
                if str(w.get("merge-multiple", "false")).lower() == "true":
                    copy_into(self.artifacts / n, target)
                else:
                    copy_into(self.artifacts / n, target / n)
            return 0
        raise ValueError(f"action not supported here: {uses}")

    def rerun_lost(self, file, k):
        wf = yaml.safe_load(open(file))
        job = wf["jobs"][self.last]
        # The lost shard's artifact: the one named for shard k.
        lost = [p.name for p in self.artifacts.iterdir() if re.search(rf"(^|\D){k}$", p.name)]
        if len(lost) != 1:
            raise ValueError(f"no single artifact of shard {k}: {lost}")
        return self.run_job(self.last, job, wf.get("env", {}), False, drop=lost[0],
                            tag=f" without {lost[0]}")

    def merged_report(self):
        return self.artifacts / "report" / "report.json"


# ----------------------------------------------------------------------------------- GitLab


class GitLab(Ci):
    def run(self, file):
        self.doc = yaml.safe_load(open(file))
        reserved = {"stages", "variables", "default", "include", "workflow", "image", "services",
                    "before_script", "after_script", "cache"}
        self.jobs = {k: v for k, v in self.doc.items() if k not in reserved and not k.startswith(".")}
        self.store = self.work / "artifacts"
        self.store.mkdir(parents=True, exist_ok=True)
        status = {}
        failed_before = False
        for stage in self.doc.get("stages", ["build", "test", "deploy"]):
            names = [n for n, j in self.jobs.items() if j.get("stage", "test") == stage]
            for n in names:
                job = self.jobs[n]
                if failed_before and job.get("when", "on_success") != "always":
                    self.report(n, 1, "skipped: an earlier stage failed")
                    status[n] = 1
                    continue
                status[n] = self.run_job(n, job)
                self.last = n
            failed_before = failed_before or any(status[n] != 0 for n in names)
        return status

    def instances(self, name, job):
        n = job.get("parallel")
        if not n:
            return [(name, {})]
        return [(f"{name} {i}/{n}", {"CI_NODE_INDEX": str(i), "CI_NODE_TOTAL": str(n)})
                for i in range(1, n + 1)]

    def run_job(self, name, job, drop=None, tag=""):
        insts = self.instances(name, job)
        with concurrent.futures.ThreadPoolExecutor(max_workers=len(insts)) as pool:
            rcs = list(pool.map(lambda i: self.run_instance(name, job, i[0], i[1], drop, tag),
                                insts))
        return max(rcs)

    def run_instance(self, name, job, label, extra, drop, tag):
        label += tag
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", label).strip("-")
        ws = self.work / "jobs" / slug
        shutil.rmtree(ws, ignore_errors=True)
        ws.mkdir(parents=True)
        log = self.work / f"{slug}.log"
        log.write_text("")
        copy_source(self.src, ws)  # the clone
        needs = job.get("needs")
        if needs is None:  # the artifacts of every job of the earlier stages
            stages = self.doc.get("stages", [])
            mine = stages.index(job.get("stage", "test"))
            needs = [n for n, j in self.jobs.items() if stages.index(j.get("stage", "test")) < mine]
        for n in needs:
            n = n["job"] if isinstance(n, dict) else n
            for inst in sorted(self.store.glob(self._slug(n) + "*")):
                if drop and inst.name == drop:
                    continue
                copy_into(inst, ws)
        variables = {**{k: str(v) for k, v in (self.doc.get("variables") or {}).items()},
                     **self.vars, **{k: str(v) for k, v in (job.get("variables") or {}).items()}}
        env = base_env({**variables, **extra, "CI": "true", "GITLAB_CI": "true",
                        "CI_PROJECT_DIR": str(ws), "CI_JOB_NAME": label})
        script = "\n".join(job["script"])
        rc = run_bash(script, ws, env, log)
        art = job.get("artifacts") or {}
        when = art.get("when", "on_success")
        if art and (when == "always" or (when == "on_success") == (rc == 0)):
            dest = self.store / slug
            shutil.rmtree(dest, ignore_errors=True)
            dest.mkdir(parents=True)
            for p in art.get("paths", []):
                for f in ws.glob(p.rstrip("/")):
                    rel = f.relative_to(ws)
                    copy_into(f, dest / rel if f.is_dir() else (dest / rel).parent)
            junit = (art.get("reports") or {}).get("junit") or []
            for pattern in [junit] if isinstance(junit, str) else junit:
                reports = list(ws.glob(pattern))
                if not reports:
                    with open(log, "a") as out:
                        out.write(f"artifacts:reports:junit: nothing matches {pattern}\n")
                    rc = rc or 1
                for r in reports:
                    ET.parse(r)  # GitLab reads them as JUnit XML
        self.report(label, rc, log)
        return rc

    @staticmethod
    def _slug(name):
        return re.sub(r"[^A-Za-z0-9_.-]+", "-", name).strip("-")

    def rerun_lost(self, file, k):
        job = self.jobs[self.last]
        parallel = [n for n, j in self.jobs.items() if j.get("parallel")]
        lost = f"{self._slug(parallel[0])}-{k}-{self.jobs[parallel[0]]['parallel']}"
        return self.run_job(self.last, job, drop=lost, tag=f" without {lost}")

    def merged_report(self):
        return self.store / self._slug(self.last) / "merged" / "report.json"


# ------------------------------------------------------------------------------- Kubernetes


class Kubernetes(Ci):
    def run(self, file):
        self.docs = [d for d in yaml.safe_load_all(open(file)) if d]
        self.volumes = {}
        status = {}
        for d in self.docs:
            if d["kind"] == "PersistentVolumeClaim":
                v = self.work / "volumes" / d["metadata"]["name"]
                shutil.rmtree(v, ignore_errors=True)
                v.mkdir(parents=True)
                self.volumes[d["metadata"]["name"]] = v
                self.report(f"claim {d['metadata']['name']}", 0, v)
            elif d["kind"] == "Job":
                status[d["metadata"]["name"]] = self.run_job(d)
                self.last = d
            else:
                raise ValueError(f"kind not supported here: {d['kind']}")
        return status

    def run_job(self, job, volumes=None, tag=""):
        spec = job["spec"]
        indexed = spec.get("completionMode") == "Indexed"
        n = spec.get("completions", 1)
        indices = list(range(n)) if indexed else [None]
        workers = spec.get("parallelism", 1) if indexed else 1
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
            rcs = list(pool.map(lambda i: self.run_pod(job, i, volumes or self.volumes, tag),
                                indices))
        return max(rcs)

    def run_pod(self, job, index, volumes, tag):
        name = job["metadata"]["name"]
        label = name + ("" if index is None else f" index {index}") + tag
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", label).strip("-")
        log = self.work / f"{slug}.log"
        log.write_text("")
        pod = job["spec"]["template"]["spec"]
        claims = {v["name"]: volumes[v["persistentVolumeClaim"]["claimName"]]
                  for v in pod.get("volumes", [])}
        rc = 0
        for c in pod["containers"]:
            mounts = {m["mountPath"]: claims[m["name"]] for m in c.get("volumeMounts", [])}
            mapping = {**mounts, **{k: pathlib.Path(v) for k, v in self.image_paths.items()}}

            def local(value):
                for path, folder in mapping.items():
                    if value == path or value.startswith(path.rstrip("/") + "/"):
                        return str(folder) + value[len(path.rstrip("/")):]
                return value

            env = {e["name"]: local(str(e.get("value", ""))) for e in c.get("env", [])}
            if index is not None:
                env["JOB_COMPLETION_INDEX"] = str(index)
            full = base_env(env)
            if self.image_bin:
                full["PATH"] = self.image_bin + ":" + full["PATH"]
            cwd = self.work / "pods" / slug
            shutil.rmtree(cwd, ignore_errors=True)
            cwd.mkdir(parents=True)
            # The pod's own /tmp, gone with the pod as a real pod's is: a job's `mktemp -d`
            # (kubernetes.yaml's) lands there, not in this machine's /tmp, which it filled
            # before (three 9 MB folders a run, never removed).
            (cwd / "tmp").mkdir()
            full["TMPDIR"] = str(cwd / "tmp")
            argv = list(c["command"]) + list(c.get("args", []))
            with open(log, "a") as out:
                r = subprocess.run(argv, cwd=cwd, env=full, stdout=out, stderr=subprocess.STDOUT)
            rc = rc or r.returncode
        self.report(label, rc, log)
        return rc

    def rerun_lost(self, file, k):
        # The merge Job against a copy of the volumes without shard k's part and JUnit.
        copies = {}
        for name, v in self.volumes.items():
            c = self.work / "volumes-lost" / name
            shutil.rmtree(c, ignore_errors=True)
            shutil.copytree(v, c)
            for f in list(c.rglob(f"report-{k}-of-*.json")) + list(c.rglob(f"port-{k}.xml")):
                f.unlink()
            shutil.rmtree(c / "merged", ignore_errors=True)
            copies[name] = c
        self.lost_volumes = copies
        return self.run_job(self.last, copies, tag=f" without shard {k}")

    def merged_report(self):
        for v in self.volumes.values():
            r = v / "merged" / "report.json"
            if r.exists():
                return r
        return pathlib.Path("(none)")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("engine", choices=["github", "gitlab", "kubernetes"])
    p.add_argument("file")
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--var", action="append", default=[])
    p.add_argument("--lost", type=int)
    p.add_argument("--image-path", action="append", default=[])
    p.add_argument("--image-bin")
    args = p.parse_args(argv[1:])
    ci = {"github": GitHub, "gitlab": GitLab, "kubernetes": Kubernetes}[args.engine](args)
    shutil.rmtree(ci.work, ignore_errors=True)
    ci.work.mkdir(parents=True)
    status = ci.run(args.file)
    ok = all(rc == 0 for rc in status.values())
    # Kept apart: the rerun below writes a merge of its own.
    final = ci.work / "merged-report"
    if ci.merged_report().is_file():
        shutil.copytree(ci.merged_report().parent, final)
    print(f"merged report: {final / 'report.json'}")
    if args.lost:
        rc = ci.rerun_lost(args.file, args.lost)
        log = sorted(ci.work.glob("*without*.log"))
        text = "".join(l.read_text() for l in log)
        if rc == 0:
            print(f"ci: the merge without shard {args.lost} passed: it must fail")
            ok = False
        elif "INCOMPLETE" not in text:
            print(f"ci: the merge without shard {args.lost} failed, but not as INCOMPLETE")
            ok = False
        else:
            print(f"ci: the merge without shard {args.lost} failed, INCOMPLETE, as it must")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
