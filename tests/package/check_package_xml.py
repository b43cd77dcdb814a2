#!/usr/bin/env python3
"""Validates package.xml as a format 3 ROS package manifest with catkin_pkg, the parser
catkin, colcon and bloom use, and checks it agrees with the CMake project.

usage: check_package_xml.py <package.xml> <CMake project name> <CMake project version>

Exits 0 when valid; 1 with the reasons otherwise.
"""

import os
import sys
import tempfile

from catkin_pkg.package import InvalidPackage, parse_package


def check(path, name, version):
    """Returns the list of problems of the manifest at path (empty when it is right)."""
    try:
        # parse_package validates the manifest (XML, required tags, formats, names) and
        # raises InvalidPackage on any error; OSError when the file is missing.
        package = parse_package(path)
    except (InvalidPackage, OSError) as error:
        return ["not a valid package manifest: %s" % error]

    problems = []
    if package.package_format != 3:
        problems.append("format is %d, not 3" % package.package_format)
    if package.name != name:
        problems.append("name is %r, the CMake project is %r" % (package.name, name))
    if package.version != version:
        problems.append("version is %r, the CMake project's is %r" % (package.version, version))
    if package.licenses != ["BSD-3-Clause"]:
        problems.append("licenses are %r, not ['BSD-3-Clause']" % package.licenses)
    if not package.maintainers:
        problems.append("no maintainer")
    expected = {
        "buildtool_depends": {"cmake"},
        # <depend> is build, build_export and exec dependency at once.
        "build_depends": {"libpcl-all-dev", "eigen", "boost"},
        "build_export_depends": {"libpcl-all-dev", "eigen", "boost"},
        "exec_depends": {"libpcl-all-dev", "eigen", "boost"},
        "test_depends": {"gtest"},
    }
    for field, names in expected.items():
        found = {d.name for d in getattr(package, field)}
        if not names <= found:
            problems.append("%s lacks %s" % (field, sorted(names - found)))
    build_types = [e.content for e in package.exports if e.tagname == "build_type"]
    if build_types != ["cmake"]:
        problems.append("export build_type is %r, not ['cmake']" % build_types)
    return problems


def rejects_broken_copy(path, name, version):
    """True when check() finds problems in a copy of the manifest without its <license>,
    which format 3 requires: proves the validation above can fail with this catkin_pkg.
    Only called on a manifest that check() accepted, so the tag is there."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    start, end = text.find("<license>"), text.find("</license>")
    broken = text[:start] + text[end + len("</license>"):]
    with tempfile.TemporaryDirectory() as folder:
        copy = os.path.join(folder, "package.xml")
        with open(copy, "w", encoding="utf-8") as f:
            f.write(broken)
        return bool(check(copy, name, version))


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    path, name, version = argv[1:]
    problems = check(path, name, version)
    if not problems and not rejects_broken_copy(path, name, version):
        problems.append("catkin_pkg accepted a manifest without <license>: it does not validate")
    for problem in problems:
        print("%s: %s" % (path, problem), file=sys.stderr)
    if not problems:
        print("%s: valid format 3 manifest of %s %s" % (path, name, version))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
