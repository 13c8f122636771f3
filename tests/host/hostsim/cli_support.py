"""What the hostsim CLI tests share: checking an exit status and stderr, a fresh output folder, and an edited
copy of a mission file."""
import os
import re
import shutil
import sys


def expect(result, status, pattern=None):
    """Exits the test unless `result` (subprocess.run) ended with `status` and its stderr matches `pattern`."""
    if result.returncode != status:
        sys.exit("expected exit %d, got %d\nstdout: %s\nstderr: %s" % (status, result.returncode, result.stdout,
                                                                     result.stderr))
    if pattern and not re.search(pattern, result.stderr):
        sys.exit("stderr does not match %r:\n%s" % (pattern, result.stderr))
    return result


def fresh(work, name):
    """work/name, removed if it exists (work created)."""
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    return path


def edited_copy(source, work, name, replace):
    """work/name: the text of `source` with each (old, new) of `replace` applied; each old must occur."""
    with open(source) as f:
        text = f.read()
    for old, new in replace:
        assert old in text, old
        text = text.replace(old, new)
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path
