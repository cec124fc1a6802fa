"""What the Python tests share: the program under test and the repository's files."""

import json
import os
import subprocess

EXECUTABLE = os.environ["ASCENT_EXECUTABLE"]
SOURCE_DIR = os.environ["ASCENT_SOURCE_DIR"]
EXAMPLES_DIR = os.path.join(SOURCE_DIR, "examples")
SCHEMA_DIR = os.path.join(SOURCE_DIR, "resources", "schema")


def shipped_examples():
    """Every scenario file in examples/, by path."""
    return sorted(os.path.join(EXAMPLES_DIR, name) for name in os.listdir(EXAMPLES_DIR)
                  if name.endswith(".json"))


def run(*arguments, check=True):
    """The program run headless in English; its CompletedProcess (text)."""
    env = dict(os.environ, LC_ALL="C.UTF-8", QT_QPA_PLATFORM="offscreen")
    result = subprocess.run([EXECUTABLE, "--language", "en", *arguments], capture_output=True, text=True,
                            env=env, timeout=120)
    if check and result.returncode != 0:
        raise AssertionError(f"ascent {' '.join(arguments)}: exit {result.returncode}: {result.stderr}")
    return result


def report(*arguments):
    """The JSON report of `ascent ... --report json`."""
    return json.loads(run(*arguments, "--report", "json").stdout)
