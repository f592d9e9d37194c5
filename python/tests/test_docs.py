"""The Python examples of the docs tell the truth: in README.md and docs/*.md, a ```python block
followed by one line of prose saying "prints" and a ```text block is run from the repository root with the
module under test, and must print that text. (tests/apps/docs_test.cpp checks the ```sh
blocks; Python ones are checked here, where the module is built: not in the sanitizer build.)"""

import glob
import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLE = re.compile(r"```python\n(.*?)```\n\n[^\n]*prints[^\n]*\n\n```text\n(.*?)```", re.S)


def test_python_examples_print_what_the_docs_say():
    files = [os.path.join(SOURCE_DIR, "README.md")] + sorted(glob.glob(os.path.join(SOURCE_DIR, "docs", "*.md")))
    checked = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for code, output in EXAMPLE.findall(text):
            done = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, capture_output=True, text=True, timeout=300)
            assert (done.returncode, done.stdout + done.stderr) == (0, output), path
            checked += 1
    assert checked >= 1
