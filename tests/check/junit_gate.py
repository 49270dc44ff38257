#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""junit_gate.py FILE: read the JUnit XML that `flatride check --junit FILE` wrote, as a CI
system would, and fail (exit 1) when it is missing, not well-formed, holds no testcase, its
counts disagree with its testcases, or any testcase failed or erred. Prints each failure's
message (with the diff page it names) and one summary line."""
import sys
import xml.etree.ElementTree as ET


def main(path):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        print(f"junit_gate: {path}: {e}")
        return 1
    if root.tag != "testsuites":
        print(f"junit_gate: {path}: the root is <{root.tag}>, not <testsuites>")
        return 1
    cases = root.findall("./testsuite/testcase")
    failed = [c for c in cases if c.find("failure") is not None or c.find("error") is not None]
    skipped = [c for c in cases if c.find("skipped") is not None]
    declared = (int(root.get("tests", "-1")),
                int(root.get("failures", "0")) + int(root.get("errors", "0")))
    if not cases or declared != (len(cases), len(failed)):
        print(f"junit_gate: {path}: {len(cases)} testcases, {len(failed)} failed, but the file "
              f"says tests={declared[0]}, failures+errors={declared[1]}")
        return 1
    for c in failed:
        node = c.find("failure") if c.find("failure") is not None else c.find("error")
        print(f"  {c.get('name')}: {node.get('type')}: {(node.text or '').splitlines()[0]}")
        for line in (node.text or "").splitlines()[1:]:
            print(f"    {line}")
    print(f"junit_gate: {path}: {len(cases)} testcases, {len(failed)} failed or erred, "
          f"{len(skipped)} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: junit_gate.py FILE")
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
