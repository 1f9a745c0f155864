"""What the command-line test scripts share: a fresh work folder, running slasim, writing an input,
collecting failed checks, and a walk for non-finite numbers in a JSON document."""
import json
import math
import os
import shutil
import subprocess
import sys


class CliChecks:
    def __init__(self, slasim, work):
        self.slasim, self.work, self.failures = slasim, work, []
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)

    def check(self, name, ok, detail=""):
        if not ok:
            self.failures.append(f"{name}: {detail}")

    def run(self, *args):
        return subprocess.run([self.slasim, *args], capture_output=True, text=True)

    def write(self, name, obj):
        path = os.path.join(self.work, name)
        with open(path, "w") as f:
            f.write(obj if isinstance(obj, str) else json.dumps(obj))
        return path

    def finish(self, script):
        if self.failures:
            print("\n".join(self.failures))
            sys.exit(1)
        print(f"{script}: all checks passed")


def finite_everywhere(j):
    if isinstance(j, float):
        return math.isfinite(j)
    if isinstance(j, dict):
        return all(finite_everywhere(v) for v in j.values())
    if isinstance(j, list):
        return all(finite_everywhere(v) for v in j)
    return True
