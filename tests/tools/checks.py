"""A minimal assertion collector for the tool tests: every check is counted, every
failure reported, and the closing line is the plain 'N passed, N failed'."""

import sys


class Checks:
    def __init__(self, name):
        self.name, self.failures, self.count = name, [], 0

    def __call__(self, what, cond):
        self.count += 1
        if not cond:
            self.failures.append(what)

    def finish(self):
        for f in self.failures:
            print("FAIL:", f)
        print(f"{self.name}: {self.count - len(self.failures)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)
