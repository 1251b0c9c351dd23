"""The command line under test, as the fabrication tests call it. Each test script sets
EXECUTABLE from its first argument (ctest passes anygeo-run's path) before unittest starts."""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXECUTABLE = None


def run(*arguments):
    """anygeo-run's stdout and stderr together; a non-zero exit fails the test with its stderr."""
    done = subprocess.run([EXECUTABLE, *arguments], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"anygeo-run {' '.join(arguments)}: {done.stderr}")
    return done.stdout + done.stderr
