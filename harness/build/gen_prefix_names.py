#!/usr/bin/env python3
"""Lists the file-scope names the C library part of the prefix header declares, for C and C++.

Visual C declared far fewer C library names in a lab program than glibc's headers, force-included
by glgrade_prefix.h, do (`time`, `y0`, `index`, `random`, `select`...). A submission that defines
one of these names itself gets it renamed (harness/build/renames.h); this is the list of names
that need it.

The compiler decides, not a parser of ours: every identifier that the system headers of the
preprocessed prefix contain is declared once more, `struct glgrade_probe_t* NAME;`, in one probe
file; the lines the compiler rejects name exactly the identifiers a student's global of that name
would collide with (functions, variables, typedefs, enumerators, object-like macros; not struct
members, parameters or function-like macros, which a global does not meet). Object-like macros
are listed whatever the probe says: one that expands to nothing would break a declarator too.
GL, GLU and glgrade's own headers are left out: a student does not redefine those names, and the
runner looks some of them up (WinMain).

Writes a C++ fragment: two sorted arrays of string literals, kPrefixNamesC and kPrefixNamesCxx.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

IDENT = re.compile(r"\b[A-Za-z][A-Za-z0-9_]*\b")
LINE_MARKER = re.compile(r'^# (\d+) "([^"]*)"')
DEFINE = re.compile(r"^#define ([A-Za-z][A-Za-z0-9_]*)(\(?)")

KEYWORDS = set("""
auto break case char const continue default do double else enum extern float for goto if inline
int long register restrict return short signed sizeof static struct switch typedef union unsigned
void volatile while asm typeof alignas alignof bool catch class constexpr const_cast decltype
delete dynamic_cast explicit export false friend mutable namespace new noexcept nullptr operator
private protected public reinterpret_cast static_assert static_cast template this thread_local
throw true try typeid typename using virtual wchar_t char8_t char16_t char32_t concept consteval
constinit co_await co_return co_yield requires final override
""".split())


def is_grader_or_gl(path, include_dir):
    p = os.path.realpath(path) if os.path.isabs(path) else path
    return (p.startswith(include_dir + os.sep) or "/GL/" in p or "/KHR/" in p)


def from_system_headers(compiler, lang, include_dir, prefix):
    """Identifiers and object-like macro names the prefix gets from the C (and C++) library."""
    base = compiler + ["-x" + lang, "-w", "-I" + include_dir, "-E"]
    text = subprocess.run(base + [prefix], check=True, capture_output=True, text=True).stdout
    idents, current = set(), ""
    for line in text.splitlines():
        m = LINE_MARKER.match(line)
        if m:
            current = m.group(2)
            continue
        if current.startswith("<") or is_grader_or_gl(current, include_dir):
            continue
        idents.update(IDENT.findall(line))
    defines = subprocess.run(base + ["-dD", prefix], check=True, capture_output=True, text=True)
    objects, current = set(), ""
    for line in defines.stdout.splitlines():
        m = LINE_MARKER.match(line)
        if m:
            current = m.group(2)
            continue
        d = DEFINE.match(line)
        if not d or is_grader_or_gl(current, include_dir) or current == "<command-line>":
            continue
        if current == "<built-in>" and d.group(1).startswith("_"):
            continue
        if d.group(2) == "(":
            idents.add(d.group(1))  # the probe says whether a function of that name is declared
        else:
            objects.add(d.group(1))
    return idents - KEYWORDS, objects - KEYWORDS


def colliding(compiler, lang, include_dir, prefix, candidates):
    names = sorted(candidates)
    with tempfile.TemporaryDirectory() as tmp:
        probe = os.path.join(tmp, "probe." + ("c" if lang == "c" else "cpp"))
        with open(probe, "w") as f:
            f.write('#include "%s"\n' % prefix)
            for n in names:  # line k + 2 probes names[k]
                f.write("struct glgrade_probe_t* %s;\n" % n)
        r = subprocess.run(compiler + ["-x" + lang, "-w", "-fpermissive", "-fmax-errors=0",
                            "-fsyntax-only", "-fno-diagnostics-color", "-I" + include_dir, probe],
                           capture_output=True, text=True)
    rejected = set()
    pattern = re.compile(re.escape(probe) + r":(\d+):\d+: error:")
    for line in r.stderr.splitlines():
        m = pattern.match(line)
        if m and int(m.group(1)) >= 2:
            rejected.add(names[int(m.group(1)) - 2])
    if r.returncode != 0 and not rejected:
        sys.exit("gen_prefix_names: the probe failed without naming a line:\n" + r.stderr[:4000])
    return rejected


def names_for(compiler, lang, include_dir, prefix):
    idents, objects = from_system_headers(compiler, lang, include_dir, prefix)
    return colliding(compiler, lang, include_dir, prefix, idents) | objects


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cc", required=True)
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--cxx-std", required=True, help="the students' C++ dialect, e.g. gnu++14")
    ap.add_argument("--include", required=True, help="harness/include")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    include_dir = os.path.realpath(a.include)
    prefix = os.path.join(include_dir, "glgrade_prefix.h")
    c = names_for([a.cc], "c", include_dir, prefix)
    cxx = names_for([a.cxx, "-std=" + a.cxx_std], "c++", include_dir, prefix)
    for must in ("time", "y0", "index", "random", "remove", "exp"):  # the examples
        if must not in c or must not in cxx:
            sys.exit("gen_prefix_names: '%s' missing: the probe is broken" % must)
    with open(a.out, "w") as f:
        f.write("// Generated by harness/build/gen_prefix_names.py: do not edit.\n")
        for var, names in (("kPrefixNamesC", c), ("kPrefixNamesCxx", cxx)):
            f.write("inline constexpr const char* %s[] = {\n" % var)
            for n in sorted(names):
                f.write('    "%s",\n' % n)
            f.write("};\n")
    print("gen_prefix_names: %d C names, %d C++ names" % (len(c), len(cxx)))


if __name__ == "__main__":
    main()
