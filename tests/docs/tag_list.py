#!/usr/bin/env python3
"""CONTRIBUTING.md's list of test tags is the list CTest runs.

CONTRIBUTING.md ("How to add a test", Tags) says which tags
tests/CMakeLists.txt turns into CTest entries, in the sentence
"`tests/CMakeLists.txt` turns each tag into its own CTest entry: `a b c`",
and names the tags driven by CTest entries of their own ("`[x]`, `[y]` and
`[z]` are driven by their own CTest entries"). This script reads both and
the CMake files under tests/ and fails, naming the difference, when:
  - the sentence's tags differ from the `foreach(tag ...)` that adds the
    per-tag CTest entries in tests/CMakeLists.txt;
  - a tag said to have its own entry appears in no add_test command;
  - a listed tag is used by no test source (a CTest entry that runs nothing).
It must be able to fail: it also runs its checker on a copy of
CONTRIBUTING.md with a tag added to the sentence and requires a failure.

usage: tag_list.py CONTRIBUTING.md TESTS_DIR
"""
import pathlib
import re
import sys

SENTENCE = re.compile(r"`tests/CMakeLists\.txt`\s+turns\s+each\s+tag\s+into\s+its\s+own\s+CTest\s+entry:\s*`([^`]*)`")
OWN_ENTRIES = re.compile(r"((?:`\[[^\]`]+\]`[,\s]*(?:and\s+)?)+)are\s+driven\s+by\s+their\s+own\s+CTest\s+entries")
FOREACH = re.compile(r"foreach\(tag\s+([^)]*)\)\s*\n\s*add_test\(NAME\s+\$\{tag\}")


def problems(contributing: str, tests_dir: pathlib.Path) -> list:
    found = []
    prose = " ".join(contributing.split())  # the sentence may wrap
    m = SENTENCE.search(prose)
    if not m:
        return ["CONTRIBUTING.md: no sentence \"`tests/CMakeLists.txt` turns each tag into its own CTest entry: `...`\""]
    documented = m.group(1).split()
    top = (tests_dir / "CMakeLists.txt").read_text()
    f = FOREACH.search(top)
    if not f:
        return ["tests/CMakeLists.txt: no foreach(tag ...) followed by add_test(NAME ${tag} ...)"]
    ctest = f.group(1).split()
    for tag in documented:
        if tag not in ctest:
            found.append(f"CONTRIBUTING.md lists tag '{tag}', but tests/CMakeLists.txt adds no CTest entry for it")
    for tag in ctest:
        if tag not in documented:
            found.append(f"tests/CMakeLists.txt adds CTest entry '{tag}', which CONTRIBUTING.md does not list")
    if len(set(documented)) != len(documented):
        found.append("CONTRIBUTING.md lists a tag twice: " + " ".join(documented))

    cmake = "\n".join(p.read_text() for p in sorted(tests_dir.rglob("CMakeLists.txt")))
    add_tests = " ".join(re.findall(r"add_test\([^)]*\)", cmake))
    own = OWN_ENTRIES.search(prose)
    if not own:
        found.append("CONTRIBUTING.md: no sentence \"`[x]`, ... are driven by their own CTest entries\"")
    else:
        for tag in re.findall(r"`\[([^\]`]+)\]`", own.group(1)):
            if f"[{tag}]" not in add_tests:
                found.append(f"CONTRIBUTING.md says [{tag}] has its own CTest entry, but no add_test runs it")

    sources = "\n".join(p.read_text(errors="replace") for p in tests_dir.rglob("*.cpp"))
    for tag in ctest:
        if f"[{tag}]" not in sources:
            found.append(f"CTest entry '{tag}' runs nothing: no test source has the tag [{tag}]")
    return found


def main() -> int:
    contributing_path, tests_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    text = contributing_path.read_text()
    found = problems(text, tests_dir)
    for p in found:
        print("FAIL:", p)

    # The checker must fail on a list with one tag too many.
    mutated = re.sub(r"(turns\s+each\s+tag\s+into\s+its\s+own\s+CTest\s+entry:\s*`)", r"\1no-such-tag ", text, count=1)
    if mutated == text or not any("no-such-tag" in p for p in problems(mutated, tests_dir)):
        print("FAIL: the checker did not notice a tag added to CONTRIBUTING.md's list")
        found.append("self-check")
    if not found:
        print("OK: CONTRIBUTING.md's tags match the CTest entries")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
