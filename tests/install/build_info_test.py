#!/usr/bin/env python3
"""cmake/GranpipeBuildInfo.cmake on scratch trees: the commit of a git checkout, "-dirty"
when a tracked file changed, "unknown" outside a checkout (a source tarball, also one
unpacked inside another checkout), and the header left untouched when nothing changed (so
that a build after no commit compiles nothing again).

build_info_test.py SOURCE   (the granpipe source tree, for the script)
"""
import os
import subprocess
import sys
import tempfile

problems = []


def git(tree, *args):
    return subprocess.run(["git", "-C", tree, *args], check=True, capture_output=True,
                          text=True).stdout.strip()


def header(script, tree, out):
    subprocess.run(["cmake", f"-DSOURCE_DIR={tree}", f"-DOUTPUT={out}", "-DGIT_EXECUTABLE=git",
                    "-DBUILD_TYPE=Release", "-DCOMPILER=GNU 12.2.0", "-P", script],
                   check=True, capture_output=True)
    with open(out) as f:
        return f.read()


def expect(text, line, what):
    if line not in text:
        problems.append(f"{what}: no line '{line}' in\n{text}")


def main():
    script = os.path.join(sys.argv[1], "cmake/GranpipeBuildInfo.cmake")
    with tempfile.TemporaryDirectory(prefix="granpipe-build-info-") as tmp:
        out = os.path.join(tmp, "granpipe_build_info.hpp")
        tarball = os.path.join(tmp, "tarball")
        os.makedirs(tarball)
        text = header(script, tarball, out)
        expect(text, '#define GRANPIPE_GIT_COMMIT "unknown"', "outside a checkout")
        expect(text, "#define GRANPIPE_GIT_DIRTY false", "outside a checkout")
        expect(text, '#define GRANPIPE_BUILD_TYPE "Release"', "build type")
        expect(text, '#define GRANPIPE_COMPILER "GNU 12.2.0"', "compiler")

        repo = os.path.join(tmp, "repo")
        os.makedirs(repo)
        git(repo, "init", "-q")
        with open(os.path.join(repo, "a.txt"), "w") as f:
            f.write("a\n")
        git(repo, "add", "a.txt")
        git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "a")
        head = git(repo, "rev-parse", "HEAD")
        text = header(script, repo, out)
        expect(text, f'#define GRANPIPE_GIT_COMMIT "{head}"', "a clean checkout")
        expect(text, "#define GRANPIPE_GIT_DIRTY false", "a clean checkout")
        os.utime(out, (1, 1))
        header(script, repo, out)
        if os.stat(out).st_mtime != 1:
            problems.append("the header was rewritten though nothing changed")
        with open(os.path.join(repo, "untracked.txt"), "w") as f:
            f.write("new\n")
        expect(header(script, repo, out), "#define GRANPIPE_GIT_DIRTY false",
               "an untracked file")
        with open(os.path.join(repo, "a.txt"), "a") as f:
            f.write("b\n")
        expect(header(script, repo, out), "#define GRANPIPE_GIT_DIRTY true", "a changed file")

        inside = os.path.join(repo, "unpacked")
        os.makedirs(inside)
        expect(header(script, inside, out), '#define GRANPIPE_GIT_COMMIT "unknown"',
               "a tarball unpacked inside another checkout")
    for p in problems:
        print(f"build_info_test: {p}")
    if not problems:
        print("build_info_test: commit, dirty flag and unknown as they should be")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
